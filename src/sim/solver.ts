/**
 * A drop-in replacement for cannon-es's GSSolver that gives bit-identical results faster. GSSolver's
 * inner loop calls Equation.computeGWlambda and addToWlambda, which go through Vec3 and Mat3 methods,
 * for every equation in every iteration (~100 rows, 10 iterations, every 1 ms step: ~40 % of the
 * simulation's time in profiles). Here, once per solve, each equation's B and C come from its own
 * computeB(h) and computeC() (as in GSSolver, so subclasses keep their right-hand sides), its Jacobian
 * and the products that do not change during the iterations are copied into flat arrays, and the
 * iterations run on flat vlambda/wlambda arrays, written back to the bodies at the end.
 *
 * Every floating-point operation is GSSolver's, in the same order: G * Wlambda is summed as
 * ((sA.vi + rA.wi) + (sB.vj + rB.wj)) with each dot product x + y + z; the linear update is
 * v + (invMass * dlambda) * spatial (invMass * spatial is NOT precomputed: that would re-associate),
 * the angular one w + dlambda * (invI * rotational), with invI * rotational computed as Mat3.vmult
 * does. Equations that override computeGWlambda or addToWlambda, or act on one body twice, are solved
 * by a plain GSSolver. Measured on the standing diver: the iterations ~1.35x faster, a step ~1.08x
 * (V8 already inlines the Vec3 calls; Gauss-Seidel's serial data flow is what remains).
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
  /** per equation: the offsets of bi's and bj's records in `velocities` */
  private slotA = new Int32Array(0);
  private slotB = new Int32Array(0);
  /** per body slot (world.bodies order, then extras): vlambda xyz, wlambda xyz */
  private velocities = new Float64Array(0);
  /** bodies in equations that are not in world.bodies: GSSolver neither resets nor applies them */
  private readonly extras: Body[] = [];
  private readonly fallback = new GSSolver();

  override solve(dt: number, world: World): number {
    const equations = this.equations as SolverEquation[];
    const neq = equations.length;
    if (neq === 0) return 0;
    for (let i = 0; i !== neq; i++) {
      const c = equations[i];
      if (c.computeGWlambda !== baseGWlambda || c.addToWlambda !== baseAddToWlambda || c.bi === c.bj) {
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
      slotA[i] = 6 * this.slotOf(bi, bodies);
      slotB[i] = 6 * this.slotOf(bj, bodies);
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
    const S = this.velocities;
    S.fill(0, 0, 6 * nbodies);
    for (let k = 0; k !== extras.length; k++) {
      const b = extras[k];
      const s = 6 * (nbodies + k);
      copy3(S, s, b.vlambda.x, b.vlambda.y, b.vlambda.z);
      copy3(S, s + 3, b.wlambda.x, b.wlambda.y, b.wlambda.z);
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
        const sA0 = rows[r + SA];
        const sA1 = rows[r + SA + 1];
        const sA2 = rows[r + SA + 2];
        const sB0 = rows[r + SB];
        const sB1 = rows[r + SB + 1];
        const sB2 = rows[r + SB + 2];
        const va0 = S[a];
        const va1 = S[a + 1];
        const va2 = S[a + 2];
        const wa0 = S[a + 3];
        const wa1 = S[a + 4];
        const wa2 = S[a + 5];
        const vb0 = S[b];
        const vb1 = S[b + 1];
        const vb2 = S[b + 2];
        const wb0 = S[b + 3];
        const wb1 = S[b + 4];
        const wb2 = S[b + 5];
        // GA.multiplyVectors(vi, wi) + GB.multiplyVectors(vj, wj)
        const GWlambda =
          va0 * sA0 +
          va1 * sA1 +
          va2 * sA2 +
          (wa0 * rows[r + RA] + wa1 * rows[r + RA + 1] + wa2 * rows[r + RA + 2]) +
          (vb0 * sB0 +
            vb1 * sB1 +
            vb2 * sB2 +
            (wb0 * rows[r + RB] + wb1 * rows[r + RB + 1] + wb2 * rows[r + RB + 2]));
        let deltalambda = rows[r + INVC] * (rows[r + BS] - GWlambda - rows[r + EPS] * lambdaj);
        if (lambdaj + deltalambda < rows[r + MIN]) {
          deltalambda = rows[r + MIN] - lambdaj;
        } else if (lambdaj + deltalambda > rows[r + MAX]) {
          deltalambda = rows[r + MAX] - lambdaj;
        }
        lambda[j] = lambdaj + deltalambda;
        deltalambdaTot += deltalambda > 0.0 ? deltalambda : -deltalambda;

        // addToWlambda (bi and bj differ, so the values read above are still current)
        const sa = rows[r + MA] * deltalambda;
        S[a] = va0 + sa * sA0;
        S[a + 1] = va1 + sa * sA1;
        S[a + 2] = va2 + sa * sA2;
        const sb = rows[r + MB] * deltalambda;
        S[b] = vb0 + sb * sB0;
        S[b + 1] = vb1 + sb * sB1;
        S[b + 2] = vb2 + sb * sB2;
        S[a + 3] = wa0 + deltalambda * rows[r + IA];
        S[a + 4] = wa1 + deltalambda * rows[r + IA + 1];
        S[a + 5] = wa2 + deltalambda * rows[r + IA + 2];
        S[b + 3] = wb0 + deltalambda * rows[r + IB];
        S[b + 4] = wb1 + deltalambda * rows[r + IB + 1];
        S[b + 5] = wb2 + deltalambda * rows[r + IB + 2];
      }
      if (deltalambdaTot * deltalambdaTot < tolSquared) break;
    }

    for (let i = 0; i !== nbodies; i++) {
      const body = bodies[i];
      const s = 6 * i;
      const vl = body.vlambda;
      const wl = body.wlambda;
      const lf = body.linearFactor;
      const af = body.angularFactor;
      vl.x = S[s] * lf.x;
      vl.y = S[s + 1] * lf.y;
      vl.z = S[s + 2] * lf.z;
      const v = body.velocity;
      v.x = v.x + vl.x;
      v.y = v.y + vl.y;
      v.z = v.z + vl.z;
      wl.x = S[s + 3] * af.x;
      wl.y = S[s + 4] * af.y;
      wl.z = S[s + 5] * af.z;
      const w = body.angularVelocity;
      w.x = w.x + wl.x;
      w.y = w.y + wl.y;
      w.z = w.z + wl.z;
    }
    for (let k = 0; k !== extras.length; k++) {
      const s = 6 * (nbodies + k);
      extras[k].vlambda.set(S[s], S[s + 1], S[s + 2]);
      extras[k].wlambda.set(S[s + 3], S[s + 4], S[s + 5]);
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
    if (this.velocities.length >= 6 * n) return;
    this.velocities = new Float64Array(6 * Math.max(n, this.velocities.length / 3, 16));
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
