/**
 * Chinese names of things whose English text lives elsewhere: the curve families (the wasm
 * registry's `name` / `summary`) and the presets (web/src/presets.ts `label`). English is
 * always taken from those sources; tests/unit/i18n.test.ts checks that every family id and
 * every preset id has an entry here.
 */
export const FAMILY_ZH: Record<string, { name: string; summary: string }> = {
  lambda_mu: {
    name: 'λμ-B 三次 Bézier 曲线',
    summary: 'λμ-B 基上的三次 Bézier 曲线：λ 把曲线拉向 P1，μ 拉向 P2。',
  },
  gen_bernstein: {
    name: '广义 Bernstein Bézier 曲线',
    summary: '广义 Bernstein 基上的 n 次 Bézier 曲线，含参数 λ1..λn。',
  },
  wu_b: {
    name: '吴晓勤等四次扩展（b 型）',
    summary: '5 个控制顶点，含一个 λ 的五次多项式调配函数（λ = 0 即四次 Bernstein 基）；λ ∈ [−4, 1] 时非负，而非论文所写的 λ ∈ R。',
  },
  wu_u: {
    name: '吴晓勤等四次扩展（u 型）',
    summary: '5 个控制顶点，含一个 λ 的五次多项式调配函数（λ = 0 即四次 Bernstein 基）；λ ∈ [−4, 1] 时非负。',
  },
  wu_xia: {
    name: '邬弘毅–夏成林多参数调配函数',
    summary: '含 λ_i、μ_i 的 n 次调配函数（中间函数为 +μ_m t，见 MATH.md）；全为 0 时即 Bernstein 基。',
  },
  liu_tan_cubic: {
    name: '刘长明–檀结庆三次调配函数（类 B 样条）',
    summary: '每段 3 个函数作用于相邻控制点，每段一个 λ（λ = 0 即二次 B 样条）；论文的 −2 ≤ λ ≤ 1 保证连接点 G¹。',
  },
  liu_tan_quartic: {
    name: '刘长明–檀结庆四次调配函数（类 B 样条）',
    summary: '四次形式，每段一个 λ（中间函数已更正，见 MATH.md）；四次(λ = 0) = 三次(λ = 1)；各连接点处曲率为 0。',
  },
  xu_wang_cubic: {
    name: '徐岗–汪国昭三次调配函数（类 B 样条）',
    summary: '每段 4 个函数，每段一个 λ（b0 = (1−λt)(1−t)²/6 已更正，见 MATH.md）；λ = 1 即均匀三次 B 样条。',
  },
  xu_wang_quartic: {
    name: '徐岗–汪国昭四次调配函数（类 B 样条）',
    summary: '四次形式，每段一个 λ；λ = 0 即均匀三次 B 样条；任意公共 λ 下 G² 连续。',
  },
  lambda_mu_g1: {
    name: 'G¹ 拼接的 λμ-B 曲线段',
    summary: '三次 λμ-B 曲线段；每个连接点处 S1′(0) = β1·S0′(1) 确定下一段的 P4（每段新增两个自由点）。',
  },
  lambda_mu_g2: {
    name: 'G² 拼接的 λμ-B 曲线段',
    summary: '三次 λμ-B 曲线段；含 β1、β2 的 Beta 约束（第三式为 β1²，见 MATH.md）确定下一段的 P4、P5（一个自由点）。',
  },
  gamma: {
    name: '含 λ、μ 的 Gamma 样条',
    summary: '由控制多边形按插入比例构造的分段 λμ-B Bézier 曲线：参数分割 Δ、每个连接点的形状参数 r、每段的 λ、μ；整体参数下 C¹，各连接点 G²。',
  },
  beta: {
    name: '含 β1、β2、λ、μ 的 Beta 样条',
    summary: '由控制多边形构造的分段 λμ-B Bézier 曲线，每个连接点含 β1、β2，每段含 λ、μ；各连接点 G²；可开可闭。',
  },
};

export const PRESET_ZH: Record<string, string> = {
  'fig2-6': '图 2-6：λ = 0, 1, 3（μ = 0），平面',
  'fig2-7': '图 2-7：μ = 0, 1, 3（λ = 0），平面',
  'fig2-8': '图 2-8：λ = 0, 1, 3（μ = 0），空间',
  'fig2-9': '图 2-9：μ = 0, 1, 3（λ = 0），空间',
  'lm-neg': 'λ = μ = −3（最平：P′(0) = P′(1) = 0）',
  'gamma-example': 'Gamma 样条：第 1–2 段的 λ = 0, 1, 3',
  'beta-closed': '闭合 Beta 样条：β1、β2 与 μ = −1',
  'xu-wang': '徐岗–汪国昭三次：λ = 1（B 样条）对比 λ = −2',
  'gb-5': '广义 Bernstein，n = 5',
  'gb-3': '广义 Bernstein，n = 3：λ2 = −3, 0, 3',
};
