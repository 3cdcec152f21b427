/**
 * A lint rule over the front-end sources: no HTML sinks (innerHTML, outerHTML,
 * insertAdjacentHTML, document.write) and no dynamic code (eval, new Function, string
 * timers) anywhere in web/src — user data reaches the DOM only as text.
 */
import { readdirSync, readFileSync, statSync } from 'node:fs';
import { join, resolve } from 'node:path';
import { describe, expect, it } from 'vitest';

const SRC = resolve(import.meta.dirname, '../../web/src');
const FORBIDDEN: [RegExp, string][] = [
  [/\.innerHTML\s*=|\.outerHTML\s*=/, 'innerHTML/outerHTML assignment'],
  [/insertAdjacentHTML\s*\(/, 'insertAdjacentHTML'],
  [/document\.write(ln)?\s*\(/, 'document.write'],
  [/(^|[^.\w])eval\s*\(/, 'eval'],
  [/new\s+Function\s*\(/, 'new Function'],
  [/set(Timeout|Interval)\s*\(\s*['"`]/, 'string timer'],
  [/createContextualFragment|DOMParser\(\)\.parseFromString\([^)]*text\/html/, 'HTML parsing'],
];

function files(dir: string): string[] {
  return readdirSync(dir).flatMap((f) => {
    const p = join(dir, f);
    return statSync(p).isDirectory() ? files(p) : /\.(ts|js)$/.test(f) ? [p] : [];
  });
}

describe('lint: no HTML sinks or dynamic code in web/src', () => {
  const all = files(SRC);
  it('scans the sources', () => expect(all.length).toBeGreaterThan(20));
  for (const [re, what] of FORBIDDEN) {
    it(`no ${what}`, () => {
      const hits = all.flatMap((f) =>
        readFileSync(f, 'utf8')
          .split('\n')
          .map((line, i) => [line, i] as const)
          .filter(([line]) => re.test(line) && !line.trim().startsWith('//') && !line.trim().startsWith('*'))
          .map(([line, i]) => `${f.slice(SRC.length + 1)}:${i + 1}: ${line.trim()}`),
      );
      expect(hits).toEqual([]);
    });
  }
  it('the rule catches what it should (self-test)', () => {
    expect(FORBIDDEN[0]![0].test('el.innerHTML = x')).toBe(true);
    expect(FORBIDDEN[3]![0].test('eval(code)')).toBe(true);
    expect(FORBIDDEN[3]![0].test('retrieval(code)')).toBe(false);
  });
});
