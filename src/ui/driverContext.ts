/**
 * The online session's driver, the offline refiner, the motion opener and keeper, and the store
 * hooks, for the components.
 */
import { createContext, useContext } from 'react';
import { useStore } from 'zustand';
import { useShallow } from 'zustand/react/shallow';
import { sessionStore, type SessionState } from '../state/sessionStore';
import { offlineStore, type OfflineState } from '../state/offlineStore';
import type { OnlineSessionDriver } from './onlineSession';
import type { OfflineRefiner } from './offlineRefiner';
import type { MotionOpener } from './motionOpener';
import type { MotionKeeper } from './motionKeeper';

export const DriverContext = createContext<OnlineSessionDriver | null>(null);

export function useDriver(): OnlineSessionDriver {
  const driver = useContext(DriverContext);
  if (!driver) throw new Error('no session driver: render inside <DriverContext.Provider>');
  return driver;
}

/** A value of the session's state; React re-renders when it changes (compared shallowly). */
export const useSession = <T>(selector: (s: SessionState) => T): T =>
  useStore(sessionStore, useShallow(selector));

export const RefinerContext = createContext<OfflineRefiner | null>(null);

export function useRefiner(): OfflineRefiner {
  const refiner = useContext(RefinerContext);
  if (!refiner) throw new Error('no offline refiner: render inside <RefinerContext.Provider>');
  return refiner;
}

/** A value of the offline refinement's state (compared shallowly). */
export const useOffline = <T>(selector: (s: OfflineState) => T): T =>
  useStore(offlineStore, useShallow(selector));

/** Opening motions from outside and keeping them (links, files, the recent list). */
export interface MotionServices {
  readonly opener: MotionOpener;
  readonly keeper: MotionKeeper;
}

export const MotionContext = createContext<MotionServices | null>(null);

export function useMotions(): MotionServices {
  const motions = useContext(MotionContext);
  if (!motions) throw new Error('no motion services: render inside <MotionContext.Provider>');
  return motions;
}
