/**
 * Walks a sport's action rule (SportDefinition.sequenceProblem) breadth first from its start
 * actions: the shortest sequence that ends in each action it can reach. Sequences with the same
 * first and last action are taken to lead to the same places (true of diving, whose rule reads the
 * facing the first stand fixes and the last action's stage); a sport whose rule remembers more
 * would show it as an unreachable action here, never as a silent pass. Given an environment, the
 * rule is the environment's (an aerials start names its kicker: the other kicker's is refused).
 */
import type { SportDefinition } from '../../src/sports/sport';

export function shortestSequences(def: SportDefinition, environment?: unknown): Map<string, string[]> {
  const found = new Map<string, string[]>();
  const seen = new Set<string>();
  let frontier: string[][] = [];
  for (const start of def.startActions) {
    if (def.sequenceProblem([start], environment) !== null) continue;
    frontier.push([start]);
    found.set(start, [start]);
    seen.add(`${start}>${start}`);
  }
  while (frontier.length > 0) {
    const next: string[][] = [];
    for (const path of frontier)
      for (const action of def.actions) {
        const longer = [...path, action.id];
        const key = `${longer[0]}>${action.id}`;
        if (seen.has(key) || def.sequenceProblem(longer, environment) !== null) continue;
        seen.add(key);
        if (!found.has(action.id)) found.set(action.id, longer);
        next.push(longer);
      }
    frontier = next;
  }
  return found;
}

/**
 * For each action, the first environment (the initial one first, then the choices in order) in
 * which it can be reached, and its shortest sequence there.
 */
export function reachableIn(def: SportDefinition): Map<string, { environment: unknown; path: string[] }> {
  const environments = [
    def.environment.initial,
    ...def.environment.choices
      .map((c) => c.environment)
      .filter((e) => JSON.stringify(e) !== JSON.stringify(def.environment.initial)),
  ];
  const out = new Map<string, { environment: unknown; path: string[] }>();
  for (const environment of environments)
    for (const [action, path] of shortestSequences(def, environment))
      if (!out.has(action)) out.set(action, { environment, path });
  return out;
}
