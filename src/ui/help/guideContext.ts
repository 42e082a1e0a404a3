/** The guided first motion and the "try this" presets, for the components. */
import { createContext, useContext } from 'react';
import { useStore } from 'zustand';
import { useShallow } from 'zustand/react/shallow';
import type { FirstMotionGuide, GuideState } from './guide';

export const GuideContext = createContext<FirstMotionGuide | null>(null);

export function useGuide(): FirstMotionGuide {
  const guide = useContext(GuideContext);
  if (!guide) throw new Error('no guide: render inside <GuideContext.Provider>');
  return guide;
}

/** A value of the guide's state (compared shallowly). */
export function useGuideState<T>(selector: (s: GuideState) => T): T {
  return useStore(useGuide().store, useShallow(selector));
}
