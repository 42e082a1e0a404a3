/** The online session's driver and the store hooks, for the components. */
import { createContext, useContext } from 'react';
import { useStore } from 'zustand';
import { useShallow } from 'zustand/react/shallow';
import { sessionStore, type SessionState } from '../state/sessionStore';
import type { OnlineSessionDriver } from './onlineSession';

export const DriverContext = createContext<OnlineSessionDriver | null>(null);

export function useDriver(): OnlineSessionDriver {
  const driver = useContext(DriverContext);
  if (!driver) throw new Error('no session driver: render inside <DriverContext.Provider>');
  return driver;
}

/** A value of the session's state; React re-renders when it changes (compared shallowly). */
export const useSession = <T>(selector: (s: SessionState) => T): T =>
  useStore(sessionStore, useShallow(selector));
