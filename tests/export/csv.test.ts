/**
 * The CSV of a simulated dive: a header naming every unit, a row per recorded frame, the angular
 * momentum constant in flight (no torque about the centre of mass there), the inertia tensor and
 * rotation columns consistent with the recording.
 */
import { describe, expect, it } from 'vitest';
import { motionCsv, wholeBodyInertia } from '../../src/export/csv';
import { shippedRecording } from './recordings';
import { analyzeDive } from '../../src/sports/diving/analysis/diveAnalysis';

function table(text: string) {
  expect(text.endsWith('\r\n')).toBe(true);
  const [header, ...rows] = text.trimEnd().split('\r\n');
  const names = header.split(',');
  const values = rows.map((r) => r.split(',').map(Number));
  const column = (name: string) => {
    const i = names.indexOf(name);
    if (i < 0) throw new Error(`no column "${name}" in ${header.slice(0, 200)}`);
    return values.map((r) => r[i]);
  };
  return { names, values, column };
}

describe('CSV export', () => {
  const rec = shippedRecording('101b');
  const csv = table(motionCsv(rec));

  it('names each column with its unit, one row per recorded frame, every cell a number', () => {
    expect(csv.names.slice(0, 13)).toEqual([
      'time (s)',
      'com x (m)',
      'com y (m)',
      'com z (m)',
      'com velocity x (m/s)',
      'com velocity y (m/s)',
      'com velocity z (m/s)',
      'angular momentum x (kg m^2/s)',
      'angular momentum y (kg m^2/s)',
      'angular momentum z (kg m^2/s)',
      'inertia xx (kg m^2)',
      'inertia yy (kg m^2)',
      'inertia zz (kg m^2)',
    ]);
    expect(csv.names).toContain('somersault (deg)');
    expect(csv.names).toContain('twist (deg)');
    // every body of the recording, by its own name, with its position and orientation
    for (const b of rec.bodies)
      for (const c of ['x (m)', 'y (m)', 'z (m)', 'qx (1)', 'qy (1)', 'qz (1)', 'qw (1)'])
        expect(csv.names).toContain(`${b.name} ${c}`);
    expect(csv.names).toHaveLength(13 + 3 + 1 + 2 + 7 * rec.bodies.length);
    expect(csv.values).toHaveLength(rec.frameCount);
    for (const row of csv.values) for (const v of row) expect(Number.isFinite(v)).toBe(true);
    expect(csv.column('time (s)')[1]).toBeCloseTo(rec.frameInterval, 9);
  });

  it('keeps the angular momentum constant in flight, and it is far from zero there', () => {
    const t = csv.column('time (s)');
    const { lastSupportContact: off, touchdown: water } = rec.moments;
    expect(off).not.toBeNull();
    expect(water).not.toBeNull();
    // frames strictly between the last push and the first touch of the water
    const flight = t
      .map((time, k) => (time > off! + 0.01 && time < water! - 0.01 ? k : -1))
      .filter((k) => k >= 0);
    expect(flight.length).toBeGreaterThan(100);
    const L = ['x', 'y', 'z'].map((a) => csv.column(`angular momentum ${a} (kg m^2/s)`));
    const first = L.map((c) => c[flight[0]]);
    const size = Math.hypot(...first);
    // a somersaulting dive: tens of kg m^2/s about the lateral axis
    expect(size).toBeGreaterThan(20);
    let drift = 0;
    for (const k of flight) drift = Math.max(drift, Math.hypot(...L.map((c, i) => c[k] - first[i])));
    console.log(
      `CSV angular momentum in flight: |L| ${size.toFixed(2)} kg m^2/s, drift at most ${drift.toExponential(2)}`,
    );
    expect(drift / size).toBeLessThan(0.01);
    // while on the platform it changes (the push gives it): the test could fail
    const before = t.findIndex((time) => time > 0.5);
    expect(Math.hypot(...L.map((c) => c[before]))).toBeLessThan(size / 2);
  });

  it('the inertia tensor is symmetric positive; the somersault is the dive analysis’s', () => {
    for (const k of [0, Math.floor(rec.frameCount / 2), rec.frameCount - 1]) {
      const [xx, yy, zz, xy, xz, yz] = wholeBodyInertia(rec, k);
      // positive definite: every leading minor positive
      expect(xx).toBeGreaterThan(0);
      expect(xx * yy - xy * xy).toBeGreaterThan(0);
      const det = xx * (yy * zz - yz * yz) - xy * (xy * zz - yz * xz) + xz * (xy * yz - yy * xz);
      expect(det).toBeGreaterThan(0);
    }
    // facing the water (+z), the somersault axis is the x axis: its moment is the tensor's xx; tucked
    // or piked in the air it is far smaller than standing
    const about = csv.column('inertia about the somersault axis (kg m^2)');
    const xx = csv.column('inertia xx (kg m^2)');
    for (let k = 0; k < rec.frameCount; k += 25) expect(about[k]).toBeCloseTo(xx[k], 5);
    // 101B's pike is closed from about 1.75 s until its extension starts at 1.927 s
    const pike = Math.round(1.9 / rec.frameInterval);
    expect(about[pike]).toBeLessThan(about[0] / 2);
    console.log(
      `somersault-axis inertia: standing ${about[0].toFixed(2)}, piked at 1.9 s ${about[pike].toFixed(2)} kg m^2`,
    );
    const somersault = csv.column('somersault (deg)');
    const water = Math.round(rec.moments.touchdown! / rec.frameInterval);
    // at the first touch of the water, the somersault the dive analysis counts (its own measure of
    // the same line), within what 4 ms of rounding to a frame turns; the analysis starts counting at
    // the takeoff from the line's angle there within a half turn, the CSV from the first frame on,
    // so they may differ by whole turns made before the takeoff (a roll off the platform's edge)
    const analysis = analyzeDive(rec, 5);
    const apart = somersault[water] - analysis.somersaultDegrees;
    expect(Math.abs(apart - 360 * Math.round(apart / 360))).toBeLessThan(5);
    const takeoff = Math.round(rec.moments.lastSupportContact! / rec.frameInterval);
    // (+ 0: a whole number of turns, -0 or 0 alike)
    expect(Math.round(apart / 360) + 0).toBe(Math.round(somersault[takeoff] / 360) + 0);
    // 101B turns a half somersault, part of it on the platform before the takeoff
    expect(somersault[water] - somersault[takeoff]).toBeGreaterThan(90);
    expect(Math.abs(csv.column('twist (deg)')[water])).toBeLessThan(45);
  });
});
