/**
 * A drop-in replacement for cannon-es's GSSolver that gives bit-identical results faster. GSSolver's
 * inner loop calls Equation.computeGWlambda and addToWlambda, which go through Vec3 and Mat3 methods,
 * for every equation in every iteration; with ~100 rows and 10 iterations per 1 ms step that method
 * traffic was ~40 % of the simulation's time. Here, once per solve, each equation's B and C come from
 * its own computeB(h) and computeC() (as in GSSolver, so subclasses keep their right-hand sides), its
 * Jacobian and the products that do not change during the iterations are copied into flat arrays,
 * and the iterations run on flat vlambda/wlambda arrays, written back to the bodies at the end.
 *
 * Every floating-point operation is GSSolver's, in the same order: G * Wlambda is summed as
 * ((sA.vi + rA.wi) + (sB.vj + rB.wj)) with each dot product x + y + z; the linear update is
 * v + (invMass * dlambda) * spatial (invMass * spatial is NOT precomputed: that would re-associate),
 * the angular one w + dlambda * (invI * rotational), with invI * rotational computed as Mat3.vmult
 * does. Equations that override computeGWlambda or addToWlambda are solved by a plain GSSolver.
 */
import { Body, Equation, GSSolver, Solver, World } from 'cannon-es';

/** what GSSolver calls: the concrete equations' computeB(h), not the base class's (a, b, h) */
type SolverEquation = Equation & { computeB(h: number): number };

// Per-equation record in `rows`: Jacobian, invI * rotational of each side, masses and SPOOK terms.
const SA = 0; // spatial A (3)
const RA = 3; // rotational A (3)
const SB = 6; // spatial B (3)
const RB = 9; // rotational B (3)
const IA = 12; // invInertiaWorldSolve_i * rotational A (3)
const IB = 15; // invInertiaWorldSolve_j * rotational B (3)
const MA = 18; // invMassSolve_i
const MB = 19; // invMassSolve_j
const BS = 20; // B
const INVC = 21; // 1 / C
const EPS = 22;
const MIN = 23;
const MAX = 24;
const STRIDE = 25;

const baseGWlambda = Equation.prototype.computeGWlambda;
const baseAddToWlambda = Equation.prototype.addToWlambda;

export class FlatGSSolver extends Solver {
  /** Gauss-Seidel iterations, as GSSolver */
  iterations = 10;
  /** the iterations stop once the sum of |delta lambda| of an iteration is below this, as GSSolver */
  tolerance = 1e-7;

  private rows = new Float64Array(0);
  private lambda = new Float64Array(0);
  /** per equation: 3 * the slot of bi and of bj in vlambda/wlambda */
  private slotA = new Int32Array(0);
  private slotB = new Int32Array(0);
  /** per body slot (world.bodies order, then extras): vlambda and wlambda, xyz */
  private vlambda = new Float64Array(0);
  private wlambda = new Float64Array(0);
  /** bodies in equations that are not in world.bodies: GSSolver neither resets nor applies them */
  private readonly extras: Body[] = [];
  private readonly fallback = new GSSolver();

  override solve(dt: number, world: World): number {
    const equations = this.equations as SolverEquation[];
    const neq = equations.length;
    if (neq === 0) return 0;
    for (let i = 0; i !== neq; i++) {
      const c = equations[i];
      if (c.computeGWlambda !== baseGWlambda || c.addToWlambda !== baseAddToWlambda) {
        return this.solveWithGSSolver(dt, world);
      }
    }

    const bodies = world.bodies;
    const nbodies = bodies.length;
    const h = dt;
    for (let i = 0; i !== nbodies; i++) bodies[i].updateSolveMassProperties();

    this.reserveEquations(neq);
    const rows = this.rows;
    const lambda = this.lambda;
    for (let i = 0; i !== neq; i++) {
      const c = equations[i];
      const r = i * STRIDE;
      lambda[i] = 0.0;
      rows[r + BS] = c.computeB(h);
      rows[r + INVC] = 1.0 / c.computeC();
    }

    // The Jacobians and body data as the iterations will see them (after every computeB).
    const extras = this.extras;
    extras.length = 0;
    const slotA = this.slotA;
    const slotB = this.slotB;
    for (let i = 0; i !== neq; i++) {
      const c = equations[i];
      const r = i * STRIDE;
      const bi = c.bi;
      const bj = c.bj;
      slotA[i] = 3 * this.slotOf(bi, bodies);
      slotB[i] = 3 * this.slotOf(bj, bodies);
      const GA = c.jacobianElementA;
      const GB = c.jacobianElementB;
      copy3(rows, r + SA, GA.spatial.x, GA.spatial.y, GA.spatial.z);
      copy3(rows, r + RA, GA.rotational.x, GA.rotational.y, GA.rotational.z);
      copy3(rows, r + SB, GB.spatial.x, GB.spatial.y, GB.spatial.z);
      copy3(rows, r + RB, GB.rotational.x, GB.rotational.y, GB.rotational.z);
      vmult(rows, r + IA, bi.invInertiaWorldSolve.elements, rows, r + RA);
      vmult(rows, r + IB, bj.invInertiaWorldSolve.elements, rows, r + RB);
      rows[r + MA] = bi.invMassSolve;
      rows[r + MB] = bj.invMassSolve;
      rows[r + EPS] = c.eps;
      rows[r + MIN] = c.minForce;
      rows[r + MAX] = c.maxForce;
    }

    const nslots = nbodies + extras.length;
    this.reserveBodies(nslots);
    const V = this.vlambda;
    const W = this.wlambda;
    V.fill(0, 0, 3 * nbodies);
    W.fill(0, 0, 3 * nbodies);
    for (let k = 0; k !== extras.length; k++) {
      const b = extras[k];
      const s = 3 * (nbodies + k);
      copy3(V, s, b.vlambda.x, b.vlambda.y, b.vlambda.z);
      copy3(W, s, b.wlambda.x, b.wlambda.y, b.wlambda.z);
    }

    const maxIter = this.iterations;
    const tolSquared = this.tolerance * this.tolerance;
    let iter = 0;
    for (iter = 0; iter !== maxIter; iter++) {
      let deltalambdaTot = 0.0;
      for (let j = 0; j !== neq; j++) {
        const r = j * STRIDE;
        const a = slotA[j];
        const b = slotB[j];
        const lambdaj = lambda[j];
        const GWlambda =
          V[a] * rows[r + SA] +
          V[a + 1] * rows[r + SA + 1] +
          V[a + 2] * rows[r + SA + 2] +
          (W[a] * rows[r + RA] + W[a + 1] * rows[r + RA + 1] + W[a + 2] * rows[r + RA + 2]) +
          (V[b] * rows[r + SB] +
            V[b + 1] * rows[r + SB + 1] +
            V[b + 2] * rows[r + SB + 2] +
            (W[b] * rows[r + RB] + W[b + 1] * rows[r + RB + 1] + W[b + 2] * rows[r + RB + 2]));
        let deltalambda = rows[r + INVC] * (rows[r + BS] - GWlambda - rows[r + EPS] * lambdaj);
        if (lambdaj + deltalambda < rows[r + MIN]) {
          deltalambda = rows[r + MIN] - lambdaj;
        } else if (lambdaj + deltalambda > rows[r + MAX]) {
          deltalambda = rows[r + MAX] - lambdaj;
        }
        lambda[j] += deltalambda;
        deltalambdaTot += deltalambda > 0.0 ? deltalambda : -deltalambda;

        // addToWlambda: both linear parts first, then both angular parts, each side in turn
        const sa = rows[r + MA] * deltalambda;
        V[a] = V[a] + sa * rows[r + SA];
        V[a + 1] = V[a + 1] + sa * rows[r + SA + 1];
        V[a + 2] = V[a + 2] + sa * rows[r + SA + 2];
        const sb = rows[r + MB] * deltalambda;
        V[b] = V[b] + sb * rows[r + SB];
        V[b + 1] = V[b + 1] + sb * rows[r + SB + 1];
        V[b + 2] = V[b + 2] + sb * rows[r + SB + 2];
        W[a] = W[a] + deltalambda * rows[r + IA];
        W[a + 1] = W[a + 1] + deltalambda * rows[r + IA + 1];
        W[a + 2] = W[a + 2] + deltalambda * rows[r + IA + 2];
        W[b] = W[b] + deltalambda * rows[r + IB];
        W[b + 1] = W[b + 1] + deltalambda * rows[r + IB + 1];
        W[b + 2] = W[b + 2] + deltalambda * rows[r + IB + 2];
      }
      if (deltalambdaTot * deltalambdaTot < tolSquared) break;
    }

    for (let i = 0; i !== nbodies; i++) {
      const body = bodies[i];
      const s = 3 * i;
      const vl = body.vlambda;
      const wl = body.wlambda;
      const lf = body.linearFactor;
      const af = body.angularFactor;
      vl.x = V[s] * lf.x;
      vl.y = V[s + 1] * lf.y;
      vl.z = V[s + 2] * lf.z;
      const v = body.velocity;
      v.x = v.x + vl.x;
      v.y = v.y + vl.y;
      v.z = v.z + vl.z;
      wl.x = W[s] * af.x;
      wl.y = W[s + 1] * af.y;
      wl.z = W[s + 2] * af.z;
      const w = body.angularVelocity;
      w.x = w.x + wl.x;
      w.y = w.y + wl.y;
      w.z = w.z + wl.z;
    }
    for (let k = 0; k !== extras.length; k++) {
      const s = 3 * (nbodies + k);
      extras[k].vlambda.set(V[s], V[s + 1], V[s + 2]);
      extras[k].wlambda.set(W[s], W[s + 1], W[s + 2]);
    }
    extras.length = 0;

    const invDt = 1 / h;
    for (let i = 0; i !== neq; i++) equations[i].multiplier = lambda[i] * invDt;
    return iter;
  }

  /** The body's slot: its index in world.bodies, else a slot after them. */
  private slotOf(body: Body, bodies: Body[]): number {
    const i = body.index;
    if (i >= 0 && i < bodies.length && bodies[i] === body) return i;
    const k = bodies.indexOf(body);
    if (k !== -1) return k;
    let e = this.extras.indexOf(body);
    if (e === -1) e = this.extras.push(body) - 1;
    return bodies.length + e;
  }

  private reserveEquations(n: number): void {
    if (this.lambda.length >= n) return;
    const size = Math.max(n, 2 * this.lambda.length, 64);
    this.rows = new Float64Array(size * STRIDE);
    this.lambda = new Float64Array(size);
    this.slotA = new Int32Array(size);
    this.slotB = new Int32Array(size);
  }

  private reserveBodies(n: number): void {
    if (this.vlambda.length >= 3 * n) return;
    const size = 3 * Math.max(n, 2 * (this.vlambda.length / 3), 16);
    this.vlambda = new Float64Array(size);
    this.wlambda = new Float64Array(size);
  }

  private solveWithGSSolver(dt: number, world: World): number {
    const gs = this.fallback;
    gs.iterations = this.iterations;
    gs.tolerance = this.tolerance;
    gs.equations = this.equations;
    try {
      return gs.solve(dt, world);
    } finally {
      gs.equations = [];
    }
  }
}

function copy3(out: Float64Array, o: number, x: number, y: number, z: number): void {
  out[o] = x;
  out[o + 1] = y;
  out[o + 2] = z;
}

/** out[o..o+2] = M v with v = src[s..s+2], exactly as Mat3.vmult */
function vmult(out: Float64Array, o: number, e: number[], src: Float64Array, s: number): void {
  const x = src[s];
  const y = src[s + 1];
  const z = src[s + 2];
  out[o] = e[0] * x + e[1] * y + e[2] * z;
  out[o + 1] = e[3] * x + e[4] * y + e[5] * z;
  out[o + 2] = e[6] * x + e[7] * y + e[8] * z;
}
