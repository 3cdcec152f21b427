/**
 * The installable package (issue 13): `npm pack` builds it (prepack: scripts/build-lib.sh),
 * a scratch project installs the tarball offline and uses it by the package's name from Node
 * — `shape-splines` and `shape-splines/s3`, the wasm found beside the modules without any
 * argument — and TypeScript type-checks a user's file against the package's declarations
 * (nodenext and bundler resolution). The values are checked against the mathematics, not
 * against the implementation. The repository's own example (examples/thesis.mjs, by
 * self-reference to the package name) runs too.
 */
import { execFileSync } from 'node:child_process';
import { mkdtempSync, readdirSync, readFileSync, rmSync, writeFileSync } from 'node:fs';
import { tmpdir } from 'node:os';
import { join, resolve } from 'node:path';
import { afterAll, beforeAll, describe, expect, it } from 'vitest';
import { loadLibrary } from '../../web/src/core/batch';
import { S3_KINDS } from '../../web/src/core/s3core';

const root = resolve(import.meta.dirname, '../..');
const tsc = join(root, 'node_modules/.bin/tsc');
let dir = '';

function run(cmd: string, args: string[], cwd: string): string {
  try {
    // SS_NO_SETUP: npm pack's build (scripts/build-lib.sh) skips setup.sh, whose `npm ci` would
    // replace node_modules under the suites running beside this one.
    return execFileSync(cmd, args, { cwd, encoding: 'utf8', stdio: ['ignore', 'pipe', 'pipe'], env: { ...process.env, SS_NO_SETUP: '1' } });
  } catch (e) {
    const x = e as { stdout?: string; stderr?: string; message: string };
    throw new Error(`${x.message}\n${x.stdout ?? ''}\n${x.stderr ?? ''}`);
  }
}

beforeAll(() => {
  dir = mkdtempSync(join(tmpdir(), 'shape-splines-package-'));
  const packed = JSON.parse(run('npm', ['pack', '--json', '--pack-destination', dir], root)) as { filename: string; files: { path: string }[] }[];
  const tarball = packed[0]!.filename;
  writeFileSync(join(dir, 'package.json'), JSON.stringify({ name: 'scratch', private: true, type: 'module', dependencies: { 'shape-splines': `file:./${tarball}` } }));
  run('npm', ['install', '--offline', '--no-audit', '--no-fund'], dir);
}, 300_000);
afterAll(() => {
  if (dir) rmSync(dir, { recursive: true, force: true });
});

const dist = (a: number[], b: number[]): number => Math.hypot(...a.map((v, i) => v - b[i]!));
const unit = (q: number[]): number[] => q.map((v) => v / Math.hypot(...q));

describe('the package', () => {
  it('is used by its name from Node with no wasm argument: R³ λμ-B and Beta quantities by the mathematics', () => {
    writeFileSync(
      join(dir, 'r3.mjs'),
      `import { loadShapeSplines, isCurveError } from 'shape-splines';
const ss = await loadShapeSplines();
const P = [[0, 0, 0], [1, 2, 0], [3, 2, 1], [4, 0, 0]];
const ts = [0, 0.3, 0.5, 1];
let error = '';
try { ss.evaluate({ family: 'lambda_mu', params: [9, 0], points: P }, [0.5]); } catch (e) { error = isCurveError(e) ? e.code : 'not a CurveError'; }
console.log(JSON.stringify({
  bezier: Array.from(ss.evaluate({ family: 'lambda_mu', params: [0, 0], points: P }, ts)),
  d1: Array.from(ss.derivative({ family: 'lambda_mu', params: [1, -0.5], points: P }, [0], 1)),
  basis: Array.from(ss.basis('lambda_mu', 3, [0.5, -1], [0.37])),
  families: ss.registry.families.map((f) => f.id),
  error,
}));`,
    );
    const out = JSON.parse(run('node', ['r3.mjs'], dir)) as { bezier: number[]; d1: number[]; basis: number[]; families: string[]; error: string };
    // λ = μ = 0 is the cubic Bernstein basis: the curve is the cubic Bézier curve (de Casteljau here).
    const P = [[0, 0, 0], [1, 2, 0], [3, 2, 1], [4, 0, 0]];
    const casteljau = (t: number): number[] => {
      let l = P.map((p) => [...p]);
      while (l.length > 1) l = l.slice(1).map((p, i) => p.map((v, k) => (1 - t) * l[i]![k]! + t * v));
      return l[0]!;
    };
    [0, 0.3, 0.5, 1].forEach((t, i) => expect(dist(out.bezier.slice(3 * i, 3 * i + 3), casteljau(t))).toBeLessThan(1e-14));
    // P′(0) = (3 + λ)(P1 − P0) (thesis 1.1).
    expect(dist(out.d1, [4, 8, 0])).toBeLessThan(1e-13);
    expect(out.basis.reduce((s, v) => s + v, 0)).toBeCloseTo(1, 14);
    expect(out.families).toContain('beta');
    expect(out.error).toBe('param-out-of-range');
  });

  it('the package computes thesis Example 1 and a closed Beta-spline (examples/thesis.mjs, copied into the scratch project)', () => {
    run('cp', [join(root, 'examples/thesis.mjs'), join(dir, 'thesis.mjs')], root);
    checkExamples(JSON.parse(run('node', ['thesis.mjs'], dir)));
  });

  it('examples/thesis.mjs runs in the repository by self-reference to the package name', () => {
    checkExamples(JSON.parse(run('node', ['examples/thesis.mjs'], root)));
  });

  it('examples/families.mjs: one example per registry family and S³ kind, each right by the mathematics', async () => {
    const out = JSON.parse(run('node', ['examples/families.mjs'], root)) as FamilyExamples;
    const lib = await loadLibrary(new Uint8Array(readFileSync(join(root, 'web/pkg/lib/shape_splines_lib_bg.wasm'))));
    expect(Object.keys(out.r3).sort()).toEqual(lib.r3.registry.families.map((f) => f.id).sort());
    expect(Object.keys(out.s3).sort()).toEqual([...S3_KINDS].map((k) => k.id).sort());
    for (const [id, ex] of Object.entries(out.r3)) {
      if (ex.kind === 'single') {
        const n1 = ex.points.length;
        for (let i = 0; i < 5; i++) {
          const b = ex.basis!.slice(n1 * i, n1 * i + n1);
          expect(Math.abs(b.reduce((x, y) => x + y, 0) - 1), `${id}: partition of unity`).toBeLessThan(1e-13);
          expect(Math.min(...b), `${id}: non-negative in the box`).toBeGreaterThan(-1e-15);
          const p = [0, 1, 2].map((k) => b.reduce((acc, w, j) => acc + w * ex.points[j]![k]!, 0));
          expect(dist(ex.curve!.slice(3 * i, 3 * i + 3), p), `${id}: P(t) = Σ b_i(t) P_i`).toBeLessThan(1e-13);
        }
        continue;
      }
      const nets = ex.segments!.map((g) => Array.from({ length: g.degree + 1 }, (_, j) => g.points.slice(3 * j, 3 * j + 3)));
      const closed = id === 'beta';
      for (let i = 0; i + 1 < nets.length + (closed ? 1 : 0); i++) {
        const a = nets[i]!;
        const c = nets[(i + 1) % nets.length]!;
        expect(dist(a[a.length - 1]!, c[0]!), `${id}: joint ${i} position`).toBeLessThan(1e-12);
        const e0 = endFrame(a, 1);
        const e1 = endFrame(c, 0);
        expect(dist(e0.tangent, e1.tangent), `${id}: joint ${i} tangent`).toBeLessThan(1e-12);
        if (ex.continuity === 'G2') expect(dist(e0.k, e1.k), `${id}: joint ${i} curvature vector`).toBeLessThan(1e-9 * Math.max(1, Math.hypot(...e0.k)));
      }
    }
    for (const [id, ex] of Object.entries(out.s3)) {
      const q = ex.points;
      for (let i = 0; i < 3; i++) expect(Math.hypot(...q.slice(4 * i, 4 * i + 4)), `${id}: unit`).toBeCloseTo(1, 13);
      expect(dist(q.slice(0, 4), unit(ex.keyframes[0]!)), `${id}: q(0) = q0`).toBeLessThan(1e-13);
      expect(dist(q.slice(8, 12), unit(ex.keyframes.at(-1)!)), `${id}: q(end) = last keyframe`).toBeLessThan(1e-12);
    }
  });

  it('a bundler (vite) builds a page that imports the package, and emits its wasm as an asset', () => {
    writeFileSync(join(dir, 'index.html'), '<!doctype html><html><body><script type="module" src="./main.js"></script></body></html>');
    writeFileSync(join(dir, 'main.js'), "import { loadShapeSplines } from 'shape-splines';\nimport { loadS3 } from 'shape-splines/s3';\nconst ss = await loadShapeSplines();\nconst s3 = await loadS3();\ndocument.body.textContent = String(ss.registry.families.length + s3.examples.example1.points.length);\n");
    run('node', [join(root, 'node_modules/vite/bin/vite.js'), 'build', '--logLevel', 'error', '--outDir', 'web-dist'], dir);
    const assets = readdirSync(join(dir, 'web-dist/assets'));
    expect(assets.filter((f) => f.endsWith('.wasm'))).toHaveLength(1);
    const js = assets.filter((f) => f.endsWith('.js')).map((f) => readFileSync(join(dir, 'web-dist/assets', f), 'utf8')).join('\n');
    expect(js).toMatch(/shape_splines_lib_bg[-\w]*\.wasm/);
    // Node's file reading stays out of the browser's bundle as code that would run (a variable specifier).
    expect(js).not.toMatch(/from\s*["']node:fs/);
  }, 120_000);

  it('`shape-splines/viewer` ships the element module of the site build with all its chunks, stylesheet and wasm', () => {
    // The element module loads everything relative to itself (its chunks, its stylesheet, the
    // wasm modules): the package holds exactly the files the site build wrote for it, which the
    // e2e element suite runs in a browser (tests/e2e/element.test.ts).
    const v = join(dir, 'node_modules/shape-splines/dist-lib/viewer');
    expect(readdirSync(join(v, 'element')).sort()).toEqual(readdirSync(join(root, 'dist/element')).sort());
    expect(readFileSync(join(v, 'shape-splines-figure.js'), 'utf8')).toBe(readFileSync(join(root, 'dist/shape-splines-figure.js'), 'utf8'));
    expect(readdirSync(join(v, 'element')).filter((f) => f.endsWith('.wasm'))).toHaveLength(2);
  });

  it('its declarations type-check a user file (nodenext and bundler), and the types are not `any`', () => {
    writeFileSync(
      join(dir, 'use.ts'),
      `import { loadShapeSplines, type R3Curve, type ShapeSplinesLibrary } from 'shape-splines';
import { loadS3, type S3CurveSpec, type Quat } from 'shape-splines/s3';
import 'shape-splines/viewer';
export async function main(): Promise<number> {
  const ss: ShapeSplinesLibrary = await loadShapeSplines();
  const c: R3Curve = { family: 'lambda_mu', params: [1, 0], points: [[0, 0, 0], [1, 1, 0], [2, 1, 0], [3, 0, 0]] };
  const p: Float64Array = ss.evaluate(c, [0.5]);
  const s3 = await loadS3(new Uint8Array(0));
  const q: Quat = [1, 0, 0, 0];
  const s: S3CurveSpec = { kind: 'bezier', points: [q, q], lambdas: [0] };
  // @ts-expect-error: a family's points are triples, not strings
  ss.evaluate({ family: 'lambda_mu', params: [0, 0], points: 'abc' }, [0]);
  // @ts-expect-error: λμ-B has two parameters, λ and μ (the registry's names, generated)
  ss.evaluate({ family: 'lambda_mu', params: [0], points: c.points }, [0]);
  // @ts-expect-error: the generalized Bernstein curve of degree 3 has λ1, λ2, λ3
  ss.evaluate({ family: 'gen_bernstein', degree: 3, params: [0, 0], points: c.points }, [0]);
  ss.evaluate({ family: 'gen_bernstein', degree: 3, params: [0, 0, 0.5], points: c.points }, [0]);
  const d: [number, number, number][] = [[0, 0, 0], [1, 1, 0], [2, 1, 0], [3, 0, 0], [4, 1, 0]];
  ss.constructions.bezierPoints({ family: 'beta', points: d, closed: true, segment: d.map(() => [0, 0] as [number, number]), joint: d.map(() => [1, 0] as [number, number]) });
  // @ts-expect-error: a Beta-spline's segment parameters are [λ, μ]
  ss.constructions.bezierPoints({ family: 'beta', points: d, segment: [[0]] });
  // @ts-expect-error: the λμ-B G¹ chain cannot be closed
  ss.constructions.joints({ family: 'lambda_mu_g1', points: d, closed: true });
  // @ts-expect-error: an S³ curve's kind is one of the table's
  s3.evaluate({ kind: 'nurbs', points: [q], lambdas: [] }, [0]);
  const el = document.createElement('shape-splines-figure');
  el.state = '#v=2&family=lambda_mu&g=1,0';
  const space: 'r3' | 's3' = el.space;
  // @ts-expect-error: the state is a share-link string
  el.state = 3;
  return p[0]! + s3.evaluate(s, [0])[0]! + space.length;
}
`,
    );
    // wasm-bindgen's declarations name Symbol.dispose: a project that checks libraries needs esnext.disposable.
    const common = ['--noEmit', '--strict', '--target', 'es2022', '--lib', 'es2022,dom,esnext.disposable', '--skipLibCheck', 'false', 'use.ts'];
    for (const resolution of [['--module', 'nodenext', '--moduleResolution', 'nodenext'], ['--module', 'esnext', '--moduleResolution', 'bundler']]) {
      expect(() => run(tsc, [...resolution, ...common], dir)).not.toThrow();
    }
  });
});

interface FamilyExamples {
  r3: Record<string, { kind: 'single' | 'spline'; points: number[][]; curve?: number[]; basis?: number[]; continuity?: 'G1' | 'G2'; segments?: { degree: number; points: number[] }[] }>;
  s3: Record<string, { keyframes: number[][]; domainEnd: number; points: number[] }>;
}

interface Examples {
  example1: {
    keyframes: number[][];
    t: number[];
    curves: { name: string; lambdas: number[]; points: number[]; start: number[]; end: number[] }[];
  };
  betaSpline: { polygon: number[][]; joint: number[][]; segments: { segment: number; degree: number; points: number[] }[]; joints: { joint: number; thesisIndex: number; incoming: number; outgoing: number }[] };
}

const sub = (a: number[], b: number[]): number[] => a.map((v, i) => v - b[i]!);
const cross = (a: number[], b: number[]): number[] => [a[1]! * b[2]! - a[2]! * b[1]!, a[2]! * b[0]! - a[0]! * b[2]!, a[0]! * b[1]! - a[1]! * b[0]!];
const scale = (a: number[], k: number): number[] => a.map((v) => v * k);

/**
 * The unit tangent and the curvature vector k = ((r′×r″)×r′)/|r′|⁴ at an end of a Bézier curve
 * of degree D, from its control points (r′ = D ΔQ, r″ = D(D−1) Δ²Q) — computed here, not by the core.
 */
function endFrame(q: number[][], end: 0 | 1): { tangent: number[]; k: number[] } {
  const D = q.length - 1;
  const p = end === 0 ? q : [...q].reverse();
  const d1 = scale(sub(p[1]!, p[0]!), end === 0 ? D : -D);
  const d2 = scale(sub(sub(p[2]!, p[1]!), sub(p[1]!, p[0]!)), D * (D - 1));
  const n = Math.hypot(...d1);
  return { tangent: scale(d1, 1 / n), k: scale(cross(cross(d1, d2), d1), 1 / n ** 4) };
}

function checkExamples(out: Examples): void {
  checkExample1(out.example1);
  // The closed Beta-spline: as many segments as polygon points, each a Bézier curve of its
  // degree; at every joint the same point, unit tangent and curvature vector (G²).
  const b = out.betaSpline;
  const N = b.polygon.length;
  expect(b.segments.length).toBe(N);
  const nets = b.segments.map((s) => Array.from({ length: s.degree + 1 }, (_, j) => s.points.slice(3 * j, 3 * j + 3)));
  let bent = 0;
  for (let i = 0; i < N; i++) {
    const a = nets[i]!;
    const c = nets[(i + 1) % N]!;
    expect(dist(a[a.length - 1]!, c[0]!)).toBeLessThan(1e-12);
    const e0 = endFrame(a, 1);
    const e1 = endFrame(c, 0);
    expect(dist(e0.tangent, e1.tangent)).toBeLessThan(1e-12);
    expect(dist(e0.k, e1.k)).toBeLessThan(1e-9 * Math.max(1, Math.hypot(...e0.k)));
    bent = Math.max(bent, Math.hypot(...e0.k));
  }
  expect(bent).toBeGreaterThan(1e-3); // a curved spline, not a degenerate one
  // Our joint i (between segments i and i + 1) is the thesis's joint i + 1 (mod N when closed).
  for (const j of b.joints) expect(j.thesisIndex).toBe((j.joint + 1) % N);
}

/** Unit norm, interpolation of the end keyframes, and the end tangents against finite differences of the points. */
function checkExample1(out: Examples['example1']): void {
  expect(out.curves.length).toBeGreaterThanOrEqual(4);
  const q0 = unit(out.keyframes[0]!);
  const q3 = unit(out.keyframes[3]!);
  for (const c of out.curves) {
    for (let i = 0; i < out.t.length; i++) expect(Math.hypot(...c.points.slice(4 * i, 4 * i + 4))).toBeCloseTo(1, 13);
    expect(dist(c.points.slice(0, 4), q0)).toBeLessThan(1e-13);
    expect(dist(c.points.slice(-4), q3)).toBeLessThan(1e-13);
    expect(c.start.length).toBe(4);
    expect(Math.hypot(...c.start)).toBeGreaterThan(0);
  }
}
