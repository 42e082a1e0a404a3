/**
 * The gallery panel's reading of diving's gallery.json: the committed manifest reads; a broken one
 * is refused with what is wrong; a dive's short link is the page's address with ?demo=NAME, another
 * sport's ?demo=SPORT/NAME; each sport's manifest is fetched from its own gallery dir.
 */
import { describe, expect, it } from 'vitest';
import { readFileSync } from 'node:fs';
import { readManifest } from '../../src/ui/gallery/galleryManifest';
import { DIVING_GALLERY_VIEW } from '../../src/ui/gallery/sports/diving';
import { demoLink, galleryUrl } from '../../src/ui/gallery/galleryLoad';

const committed = JSON.parse(readFileSync('public/motions/diving/gallery.json', 'utf8'));
const read = (json: unknown) => readManifest(json, 'diving', DIVING_GALLERY_VIEW.check);

describe('the gallery manifest as the panel reads it', () => {
  it('reads the committed gallery.json', () => {
    const manifest = read(committed);
    expect(manifest.entries.length).toBeGreaterThan(0);
    expect(manifest.figure.points[manifest.figure.head]).toBe('head');
  });

  it('refuses a manifest that is not one, naming the problem', () => {
    const dive = committed.dives[0];
    const cases: [unknown, RegExp][] = [
      [null, /not a gallery manifest/],
      [{ ...committed, version: 2 }, /not a gallery manifest/],
      [{ ...committed, figure: { ...committed.figure, bones: [[0, 99]] } }, /bone/],
      [{ ...committed, figure: { ...committed.figure, head: -1 } }, /head/],
      [{ ...committed, dives: 'none' }, /lists no dives/],
      [{ ...committed, dives: [{ ...dive, code: 105 }] }, /no code/],
      [
        { ...committed, dives: [{ ...dive, dd: '2.6' }] },
        /dd, entryAngle, entryRms, rise, flightTime must be numbers/,
      ],
      [{ ...committed, dives: [{ ...dive, poses: [{ t: 1, points: [[0, 0]] }] }] }, /pose does not match/],
    ];
    for (const [json, message] of cases) expect(() => read(json)).toThrow(message);
  });

  it('gives each dive a short demo link under the app base', () => {
    expect(galleryUrl('/ap/', 'diving')).toBe('/ap/motions/diving/gallery.json');
    expect(galleryUrl('/ap/', 'aerials')).toBe('/ap/motions/aerials/gallery.json');
    expect(demoLink('https://example.org/ap/', '/ap/', 'aerials/fpp')).toBe(
      'https://example.org/ap/?demo=aerials/fpp',
    );
    expect(demoLink('https://example.org/ap/?speed=0.5#m1.x', '/ap/', '105b')).toBe(
      'https://example.org/ap/?demo=105b',
    );
    expect(demoLink('http://127.0.0.1:4173/', '/', '403b-bad-entry')).toBe(
      'http://127.0.0.1:4173/?demo=403b-bad-entry',
    );
  });
});
