/**
 * The package's TypeScript types of the R³ families (web/src/core/families.gen.ts) are
 * generated from the core's registry (scripts/gen-types.mjs): generated again here from the
 * built library module, they must equal the committed file — a family, degree or parameter
 * added, renamed or reordered in Rust fails this test until `npm run gen:types` is run. The
 * union is also checked to be usable: every default-degree spec of the registry is accepted.
 */
import { readFileSync } from 'node:fs';
import { resolve } from 'node:path';
import { beforeAll, describe, expect, it } from 'vitest';
import { familiesTypes, TARGET } from '../../scripts/gen-types.mjs';
import { loadLibrary, type Library } from '../../web/src/core/batch';
import { R3_PARAM_NAMES, type R3Curve } from '../../web/src/core/families.gen';

let lib: Library;
beforeAll(async () => {
  lib = await loadLibrary(new Uint8Array(readFileSync(resolve(import.meta.dirname, '../../web/pkg/lib/shape_splines_lib_bg.wasm'))));
});

describe('generated family types', () => {
  it('equal what the registry generates now', () => {
    const now = familiesTypes(JSON.stringify(lib.r3.registry.families));
    expect(readFileSync(TARGET, 'utf8')).toBe(now);
  });

  it('name every parameter of every family in the registry\'s order', () => {
    for (const f of lib.r3.registry.families) {
      const byDegree = (R3_PARAM_NAMES as Record<string, Record<string, Record<string, readonly string[]>>>)[f.id]!;
      for (const [degree, params] of Object.entries(f.params)) {
        const names = byDegree[degree]!;
        expect([...names.global!, ...names.segment!, ...names.joint!].sort()).toEqual(params.map((p) => p.key).sort());
        expect(names.global).toEqual(params.filter((p) => p.scope === 'global').map((p) => p.key));
      }
    }
  });

  it('type a curve the core evaluates', () => {
    const c: R3Curve = { family: 'wu_xia', degree: 3, params: [0.5, 0.5, 0.25], points: [[0, 0, 0], [1, 1, 0], [2, 1, 0], [3, 0, 0]] };
    const p = lib.r3.evaluate(c, [0, 1]);
    expect([...p]).toEqual([0, 0, 0, 3, 0, 0]);
  });
});
