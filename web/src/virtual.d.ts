/** The teaching page's formulas typeset at build time (build/teachMath.ts). */
declare module 'virtual:teach-math/*' {
  const table: Readonly<Record<string, import('./teach/mathTable').MathNode>>;
  export default table;
}
declare module 'virtual:teach-math.css';
