/**
 * The fixed-step physics world. cannon-es's own stepping reads the wall clock and silently drops
 * simulated time (physics notes 1), so we own the loop: every step is exactly STEP seconds, every
 * force and controller target is applied before the solver runs, and the implicit gyroscopic step
 * (which cannon lacks) is applied to every dynamic body around the solve: its prediction before,
 * its correction after the solve and before cannon turns the bodies (gyroscopic.ts).
 */
import { Body, NaiveBroadphase, World } from 'cannon-es';
import { conserveSpin, endSpin, predictSpin, SpinState } from './gyroscopic';
import { FlatGSSolver } from './solver';
import { WorldStepper, type ContactSource } from './worldStep';

/** s: the integration step of the thesis and of every simulation here */
export const STEP = 0.001;
/** gravitational acceleration, m/s^2 */
export const GRAVITY = 9.81;
/**
 * Gauss-Seidel iterations. The physics notes used 10; measured here with the implicit PD rows at
 * 1 ms, 6 keep every invariant the tests guard (angular momentum in flight 1.3e-4, joints 0.06 mm
 * apart in flight and 0.13 mm standing, passive kinetic energy within 0.16 % in 2 s) and every
 * authored dive's number and entry, for about a quarter less time per step.
 */
export const SOLVER_ITERATIONS = 6;

/** Something that acts on the world every step: a controller, a force model, a sensor. */
export interface StepHook {
  /** before the solver: set targets, apply forces (s: time of the step's start) */
  beforeStep?(time: number): void;
  /** after the integration (s: time at the step's end) */
  afterStep?(time: number): void;
}

export class PhysicsWorld {
  readonly world: World;
  readonly h = STEP;
  /** steps taken; time is derived from it so it never accumulates rounding */
  stepCount = 0;
  private readonly hooks: StepHook[] = [];
  private dynamicBodies: Body[] = [];
  private spin = new SpinState(0);
  /** cannon's World.step(dt) without the bookkeeping we never read (worldStep.ts) */
  private readonly stepper: WorldStepper;

  constructor() {
    const world = new World({ gravity: { x: 0, y: -GRAVITY, z: 0 } as never, allowSleep: false });
    const solver = new FlatGSSolver();
    solver.iterations = SOLVER_ITERATIONS;
    solver.tolerance = 0;
    world.solver = solver;
    world.broadphase = new NaiveBroadphase();
    world.quatNormalizeFast = false;
    world.quatNormalizeSkip = 0;
    // Our own Coulomb friction rows replace cannon's, whose bound ignores the normal force (notes 7).
    world.defaultContactMaterial.friction = 0;
    world.defaultContactMaterial.restitution = 0;
    world.defaultContactMaterial.contactEquationStiffness = 1e7;
    world.defaultContactMaterial.contactEquationRelaxation = 3;
    this.world = world;
    this.stepper = new WorldStepper(world);
    this.stepper.beforeIntegrate = () => {
      const bodies = this.dynamicBodies;
      for (let i = 0; i < bodies.length; i++) conserveSpin(bodies[i], this.h, this.spin, i);
    };
  }

  get time(): number {
    return this.stepCount * this.h;
  }

  addBody(body: Body): void {
    this.world.addBody(body);
    if (body.type === Body.DYNAMIC) {
      this.dynamicBodies.push(body);
      this.spin = new SpinState(this.dynamicBodies.length);
    }
  }

  addHook(hook: StepHook): void {
    this.hooks.push(hook);
  }

  /** Contacts of the project's own collision code, made after cannon's narrowphase each step. */
  addContactSource(source: ContactSource): void {
    this.stepper.contactSources.push(source);
  }

  step(): void {
    const t = this.time;
    for (const hook of this.hooks) hook.beforeStep?.(t);
    const bodies = this.dynamicBodies;
    for (let i = 0; i < bodies.length; i++) predictSpin(bodies[i], this.h, this.spin, i);
    this.stepper.step(this.h);
    for (let i = 0; i < bodies.length; i++) endSpin(bodies[i], this.spin, i);
    this.stepCount++;
    const t1 = this.time;
    for (const hook of this.hooks) hook.afterStep?.(t1);
  }
}
