/** 教学页面正文（中文），键与 teach.en.ts 相同。`$…$` 为行内 TeX，`**…**` 为粗体。 */
import type { TEACH_EN } from './teach.en';

export const TEACH_ZH: Record<keyof typeof TEACH_EN, string> = {
  'page.title': 'Shape Splines — 论文导读',
  'page.heading': 'R³ 与 S³ 中带形状参数的样条曲线',
  'page.lead':
    '本页按章节顺序，用我们自己的话讲解赵桔焓的硕士学位论文《欧氏空间 R³ 及单位球面 S³ 中一类含参样条曲线的研究》（南昌航空大学，2016；指导教师杨军）。每一节都配有一个交互图形——与应用中相同的视图组件，只保留少量控件——并附有链接，可在应用中打开与该图形完全相同的状态。',
  'page.errata':
    '凡论文印刷有误之处，红色方框会指出：论文印的是什么、正确的公式是什么、以及原因。这些更正均经过符号与数值验证，所有图形都按更正后的公式计算。',
  'page.howto':
    '在图形中：拖动控制顶点可移动它，拖动背景可旋转视角，滚轮缩放。滑块改变形状参数；滑块标签给出基函数非负的参数范围，若论文给出的范围不同，也一并列出。',
  'page.toc': '目录',
  'page.openInApp': '在应用中打开此图形 ↗',
  'page.figure': '图 {n}',
  'page.erratum': '勘误',
  'page.printed': '论文原文',
  'page.corrected': '正确形式',
  'page.note': '注',
  'page.show': '显示：',
  'page.loading': '图形滚动到视野中时启动…',
  'page.figureError': '此图形无法启动：{message}',
  'page.footer': 'Shape Splines 的所有曲线均由 WebAssembly（Rust）计算；公式由 KaTeX 排版。本页不从网络加载任何内容。',

  'tex.type1': '第一类：',
  'tex.bothSharp': '两类均如此，且为精确范围',
  'tex.cubic': '三次：',
  'tex.quartic': '四次：',
  'tex.onePair': '整条样条只用一对参数',
  'tex.joint': '连接点',
  'tex.incoming': '前一段',
  'tex.outgoing': '后一段',
  'tex.inText': '正文',
  'tex.inCaption': '图注',
  'tex.segment': '曲线段',

  's11.title': 'λμ-B 基',
  's11.intro':
    '三次 Bézier 曲线的四个控制顶点一旦给定，曲线就完全确定：Bernstein 基没有可调参数。λμ-B 基（论文参考文献 [14]）引入两个参数：λ 作用于曲线起点一侧，μ 作用于终点一侧：',
  's11.curve': '以 $\\mathbf P_0,\\dots,\\mathbf P_3$ 为控制顶点的曲线与 Bézier 曲线的构造方式相同：',
  's11.propsTitle': '性质',
  's11.prop.unity': '**规范性（单位分解）：** 对任意 λ、μ 都有 $\\sum_i b_i(t)\\equiv1$，因此曲线是控制顶点的仿射组合。',
  's11.prop.range':
    '**非负性：** 当且仅当 $\\lambda,\\mu\\in[-3,1]$ 时，所有 $b_i$ 在 $[0,1]$ 上非负。每个 $b_i$ 都是 $t^a(1-t)^c$ 乘以一个关于 $t$ 的一次因子，因此只需检查该因子在 $t=0$ 与 $t=1$ 处的值：$1-\\lambda\\ge0$ 且 $3+\\lambda\\ge0$。在此范围内曲线位于控制多边形的凸包内。',
  's11.prop.ends': '**端点性质：** $b_i(0)=\\delta_{i0}$，$b_i(1)=\\delta_{i3}$，故 $\\mathbf P(0)=\\mathbf P_0$，$\\mathbf P(1)=\\mathbf P_3$。',
  's11.prop.monotone':
    '**参数的作用：** 固定 $t$，$\\partial b_0/\\partial\\lambda=-t(1-t)^3\\le0$，$\\partial b_1/\\partial\\lambda=t(1-t)^3\\ge0$。λ 增大时权重从 $\\mathbf P_0$ 移向 $\\mathbf P_1$，曲线被拉向 $\\mathbf P_1$；同理，μ 把权重从 $\\mathbf P_3$ 移向 $\\mathbf P_2$。',
  's11.prop.symmetry': '**对称性：** 当 $\\lambda=\\mu$ 时 $b_i(t)=b_{3-i}(1-t)$：控制多边形反向，曲线也反向。',
  's11.prop.bernstein': '**退化：** $\\lambda=\\mu=0$ 时即三次 Bernstein 基，普通 Bézier 曲线是其特例。',
  's11.derivs': '在端点处求导，得到第二章全部推导所依赖的切矢与二阶导矢（论文式 2-6，原文正确）：',
  's11.derivsMeaning':
    '与 Bézier 曲线一样，端点切矢沿控制多边形的首末两边，但长度分别带有因子 $3+\\lambda$ 与 $3+\\mu$。$\\lambda=-3$ 时 $\\mathbf P_0$ 处切矢为零；$\\lambda=1$ 时它是 Bézier 切矢的 $4/3$ 倍。',
  's11.genBernstein': 'λμ-B 基就是 §3.1.1 中 $n=3$、$(\\lambda_1,\\lambda_2,\\lambda_3)=(\\lambda,0,\\mu)$ 的广义 Bernstein 基——第三章正是借此把它推广到球面上。',
  's11.fig.caption':
    '与论文图 2-6 至图 2-9 相同的 λμ-B 曲线（控制多边形为我们自拟：论文未给出坐标）。参数组 A、B、C 叠加显示；选择要编辑的参数组，调节 λ 与 μ，拖动控制顶点。下方图表显示所编辑参数组的基函数及其和（虚线，恒等于 1）。',
  's11.fig.lambda': 'λ = 0, 1, 3',
  's11.fig.mu': 'μ = 0, 1, 3',
  's11.fig.spatial': '空间控制多边形',
  's11.fig.flat': 'λ = μ = −3',
  's11.outsideRange':
    '论文的图中使用了 λ = 3 与 μ = 3，超出了 $[-3,1]$：此时 $t>1/3$ 时 $b_0=(1-3t)(1-t)^3<0$，曲线不再保证位于控制多边形的凸包内。图形照样绘制，并给出警告；注意基函数曲线降到零以下。',

  's12.title': '其他几种带形状参数的基函数',
  's12.intro':
    '第一章还介绍了另外四种在基函数中引入形状参数的方法。两种是 Bézier 型的——曲线插值首末端点（吴晓勤等、邬弘毅–夏成林）；两种是 B 样条型的——每段曲线由若干相邻控制顶点调配而成，并有自己的 λ（刘长明–檀结庆、徐岗–汪国昭）。本节末尾的一个图形展示全部几种；勘误随处给出。',
  's12.wu.title': '1.2.1 吴晓勤等：四次 Bernstein 基的两种扩展',
  's12.wu.p': '参考文献 [12] 用一个参数 λ 以两种不同方式（$b$ 与 $u$）扩展四次 Bernstein 基。两者都像四次基一样有五个函数，但都是五次多项式（正如该小节标题所说）：',
  's12.wu.props':
    '两者对任意 λ 都满足规范性，都对称（$B_i(t)=B_{4-i}(1-t)$），$\\lambda=0$ 时都退化为四次 Bernstein 基，其曲线 $\\sum\\mathbf P_iB_i$ 插值 $\\mathbf P_0$ 与 $\\mathbf P_4$，且 $\\mathbf P\'(0)=(4+\\lambda)(\\mathbf P_1-\\mathbf P_0)$。（第二类的第四个函数印作 $u_{3,3}$，应为 $u_{3,4}$。）',
  's12.wu.err.title': '第一类并非对任意 λ 都非负',
  's12.wu.err.why':
    '每个函数都是 $t^a(1-t)^c$ 乘以一个关于 $t$ 的一次因子，它在 $[0,1]$ 上非负当且仅当它在两端非负。两端的值为 $1$、$1-\\lambda$、$4\\pm\\lambda$、$6\\pm\\lambda$，所以两类都需要 $-4\\le\\lambda\\le1$。论文对第一类写的是 $\\lambda\\in\\mathbb R$：$\\lambda=2$ 时 $b_0=(1-2t)(1-t)^4$ 在 $t>1/2$ 时为负，$\\lambda=-5$ 时 $b_1$ 在 $t=0$ 附近为负。',
  's12.wu.note':
    '两类都是下面 $n=4$ 的邬弘毅–夏成林基的特例：$b$ 型为 $\\lambda_1=\\mu_1=\\lambda$、$\\lambda_2=\\mu_2=\\lambda/2$；$u$ 型为 $\\lambda_1=\\mu_1=\\lambda$、$\\lambda_2=\\mu_2=-\\lambda/2$。',
  's12.wx.title': '1.2.2 邬弘毅–夏成林：每个控制顶点一个参数',
  's12.wx.p':
    '参考文献 [15] 给各控制顶点分配各自的参数：$\\lambda_i$ 把曲线拉向 $\\mathbf P_i$，$\\mu_i$ 拉向 $\\mathbf P_{n-i}$，因此既能整体也能局部地调整形状。记 $B_{i,n}$ 为 Bernstein 多项式，$n=2m$：',
  's12.wx.range':
    '这些函数非负当且仅当参数位于长方体 $-(n+1-i)\\le\\lambda_i,\\mu_i\\le i$ 内（论文的条件是精确的）。参数全为零时即 Bernstein 基，端点切矢为 $(n+\\lambda_1)(\\mathbf P_1-\\mathbf P_0)$ 与 $(n+\\mu_1)(\\mathbf P_n-\\mathbf P_{n-1})$。',
  's12.wx.err1.title': '中间函数应为 $+\\mu_m t$',
  's12.wx.err1.why':
    '按印刷的减号，函数之和不为 1，而是 $1-2\\mu_m t\\,B_{m,2m}(t)/(m+1)$。改为加号后，μ 项与 λ 项一样两两抵消，规范性成立。',
  's12.wx.err2.title': '奇数次：$i$ 只取到 $m$，并需要 $\\lambda_{m+1}=-\\mu_{m+1}$',
  's12.wx.err2.why':
    '对 $n=2m+1$，论文让 $i$ 取到 $m+1$，这会从两侧各定义一次 $b_m$ 与 $b_{m+1}$。取 $i=0,\\dots,m$ 时每个函数恰好定义一次。此时两个中间函数分别含有 $-\\lambda_{m+1}X$ 与 $-\\mu_{m+1}X$，其中 $X=C_{2m+1}^m\\,t^{m+1}(1-t)^{m+1}/(m+1)$ 相同，因此只有当 $\\lambda_{m+1}=-\\mu_{m+1}$ 时函数之和才为 1；论文只在参数范围中列出了这一条件。',
  's12.lt.title': '1.2.3 刘长明–檀结庆：二次 B 样条的扩展',
  's12.lt.p':
    '参考文献 [17] 把三个相邻控制顶点 $\\mathbf d_i,\\mathbf d_{i+1},\\mathbf d_{i+2}$ 调配成一段曲线，每段一个参数 λ。论文把两个定义都称为三次调配函数，其实第二个是四次的。中间函数按下文更正后：',
  's12.lt.segments':
    '第 $i$ 段为 $b_0(u)\\mathbf d_i+b_1(u)\\mathbf d_{i+1}+b_2(u)\\mathbf d_{i+2}$。它从 $\\mathbf d_i\\mathbf d_{i+1}$ 的中点走到 $\\mathbf d_{i+1}\\mathbf d_{i+2}$ 的中点，端点切矢沿控制多边形的边，并乘以 $(2+\\lambda)/2$（三次）或 $(3+\\lambda)/2$（四次）。因此相邻两段的 λ 相同时为 $C^1$，两个因子都为正时为 $G^1$。$\\lambda=0$ 时三次形式即均匀二次 B 样条；四次形式在 $\\lambda=0$ 时等于三次形式在 $\\lambda=1$ 时，且其曲率在每个连接点处为零——所以对任意 λ 都是 $G^2$ 的。',
  's12.lt.err1.title': '四次形式的中间函数应为 u(1−u)，而非 u²',
  's12.lt.err1.why':
    '按印刷的 $-2\\lambda u^2$，三个函数之和为 $1+\\lambda u^2(u-1)(2u-1)$ 而不是 1。改为 $-2\\lambda u(1-u)$ 后，规范性与对称性 $b_i(u)=b_{2-i}(1-u)$ 都恢复成立。',
  's12.lt.err2.title': '−2 ≤ λ ≤ 1 是充分条件，而非精确范围',
  's12.lt.err2.why':
    '非负性在更大的区间上成立。令 $x=u(1-u)\\in[0,\\tfrac14]$。三次形式的中间函数 $\\tfrac12[1+(2+\\lambda)x]$ 非负当且仅当 $\\lambda\\ge-6$。四次形式的中间函数为 $\\tfrac12[1+(3+\\lambda)x-2\\lambda x^2]$；当 $\\lambda<-3$ 时方括号的最小值为 $1+(3+\\lambda)^2/(8\\lambda)$，它 $\\ge0$ 当且仅当 $\\lambda^2+14\\lambda+9\\le0$，即 $\\lambda\\ge-7-2\\sqrt{10}$。论文的下界 $-2$ 仍有意义，但原因不同：低于它时三次形式的连接点切矢因子 $(2+\\lambda)/2$ 为零或变负，连接点失去 $G^1$。滑块同时标出两个范围。',
  's12.xw.title': '1.2.4 徐岗–汪国昭：均匀三次 B 样条的扩展',
  's12.xw.p': '参考文献 [18] 用一个局部参数 λ 调配四个相邻控制顶点，有三次与四次两种形式（按下文更正）：',
  's12.xw.props':
    '两者都满足规范性并且对称：$b_i(t)=b_{3-i}(1-t)$。三次形式在 $\\lambda=1$ 时、四次形式在 $\\lambda=0$ 时都是均匀三次 B 样条基。相邻两段的 λ 相同时为 $C^1$；切矢因子 $(2+\\lambda)/6$（三次）或 $(3+\\lambda)/6$（四次）为正时为 $G^1$；λ 相同时四次形式甚至是 $G^2$ 的，三次形式只在 $\\lambda=1$ 时如此。（四次形式的最后一个函数印作 $b_3^3$，应为 $b_3^4$。）',
  's12.xw.err1.title': '三次形式的第一个函数应为 (1 − λt)(1 − t)²/6',
  's12.xw.err1.why':
    '印刷的 $(1-\\lambda)(1-t)^2/6$ 不满足规范性：四个函数之和为 $1-\\lambda(1-t)^3/6$。改为 $(1-\\lambda t)$ 后和为 1，$b_0(t)=b_3(1-t)$ 符合对称性，且 $\\lambda=1$ 时给出 B 样条。',
  's12.xw.err2.title': '−2 ≤ λ ≤ 1 是充分条件，而非精确范围',
  's12.xw.err2.why':
    '当 $\\lambda<-2$ 时，$6b_1=4-(7-\\lambda)t^2+(4-\\lambda)t^3$ 在 $[0,1]$ 上的最小值为 $4-4(7-\\lambda)^3/\\big(27(4-\\lambda)^2\\big)$，直到 $\\lambda^3+6\\lambda^2-69\\lambda+89$ 的根 $-2-6\\sqrt3\\cos(\\pi/18)\\approx-12.2344$ 都非负；四次形式的下界约为 $-16.2720$。与刘–檀基一样，$-2$ 是三次形式连接点切矢 $(2+\\lambda)/6$ 为零之处。',
  's12.fig.caption':
    '整节共用一个图形：选择一种基。Bézier 型曲线（吴晓勤等、邬–夏）有五个控制顶点，B 样条型曲线有七个，每段一个 λ（滑块同时设置所编辑参数组的全部曲线段）。每个选项叠加显示几组参数值。刘–檀三次形式中 λ = −4 时基函数仍非负，但连接点切矢反向——请看连接点标记；四次形式中的 λ = −10 与 λ = −8 超出论文的 $[-2,1]$，但在精确范围之内。',
  's12.fig.wu_b': '吴晓勤等，b 型',
  's12.fig.wu_u': '吴晓勤等，u 型',
  's12.fig.wu_xia': '邬–夏，n = 4',
  's12.fig.liu_tan_cubic': '刘–檀 三次',
  's12.fig.liu_tan_quartic': '刘–檀 四次',
  's12.fig.xu_wang_cubic': '徐–汪 三次',
  's12.fig.xu_wang_quartic': '徐–汪 四次',

  's21.title': '含 λ、μ 的 Gamma 样条',
  's21.intro':
    'Böhm 的 γ 样条直接由控制多边形 $\\mathbf d_0,\\mathbf d_1,\\dots$ 构造 $G^2$ 的分段三次曲线：在控制多边形的各边上按给定比例插入 Bézier 点，每个连接点处的形状参数 $r$ 可以改变曲线形状而不破坏 $G^2$。论文把其中的三次 Bézier 曲线段换成 λμ-B 曲线段，每段有自己的 λ 与 μ。推导分两步。',
  's21.c1.title': '第一步：整体参数下的 C¹',
  's21.c1.p':
    '设曲线段 $\\mathbf P$（控制顶点 $\\mathbf P_0..\\mathbf P_3$，末端参数 $\\mu_1$）之后接 $\\mathbf Q$（$\\mathbf Q_0=\\mathbf P_3$，始端参数 $\\lambda_2$），整体参数 $u$ 上的参数区间长度为 $\\Delta_0$ 与 $\\Delta_1$。由 (2-6)，连接点两侧导矢相等当且仅当',
  's21.err1.title': '左导数应在 u = u₁ 处取值',
  's21.err1.why':
    '第一段在连接点 $u_1^-$ 处的导数应在 $u=u_1$ 处取值，此时局部参数 $(u-u_0)/\\Delta_0$ 等于 1。论文写的是 $u=u_0$，不过它的结果 $\\mathbf p\'(1)/\\Delta_0$ 是对的。',
  's21.g2.title': '第二步：G²，以及 λ、μ 为何消失',
  's21.g2.p': '记 $h_1$ 为 $\\mathbf P_1$、$h_2$ 为 $\\mathbf Q_2$ 到公切线 $\\mathbf P_2\\mathbf Q_1$ 的距离。由 (2-6)，连接点两侧的曲率为',
  's21.g2.free':
    '$G^2$ 要求两侧曲率相等（且 $\\mathbf P_1$、$\\mathbf Q_2$ 位于切线同侧、与切线共面）。代入 $C^1$ 比例 (2-1) 后，因子 $(3+\\mu_1)^2$ 与 $(3+\\lambda_2)^2$ 相互抵消，剩下的只是关于三角形面积的条件，与 λ、μ 无关：',
  's21.err2.title': 'h₁、h₂ 是 P₁ 与 Q₂ 到切线的距离',
  's21.err2.why':
    '三次曲线端点处的曲率取决于从该端数起第二个控制顶点到切线的距离：在 $t=1$ 处 $|\\mathbf P\'\\times\\mathbf P\'\'|=6(3+\\mu_1)\\,a_1h_1$。论文称 $h_1$、$h_2$ 为 $\\mathbf b_0$、$\\mathbf b_3$（即外侧端点）到公切线的距离，而它们并不出现在连接点处的曲率中。',
  's21.err3.title': '式 (2-4) 作为向量等式符号有误',
  's21.err3.why':
    '$\\mathbf P_1$ 与 $\\mathbf Q_2$ 位于切线同侧，因此 $\\Delta\\mathbf P_1=\\mathbf P_2-\\mathbf P_1$ 指向切线，$\\Delta\\mathbf Q_1=\\mathbf Q_2-\\mathbf Q_1$ 背离切线：两个叉积是相反的向量。若像上面的条件那样理解为（无符号的）三角形面积，等式就是对的。',
  's21.algo.title': '算法',
  's21.algo.p':
    '给定控制多边形 $\\mathbf d_0..\\mathbf d_{n+2}$（$n$ 段）、参数分割 $\\Delta_0..\\Delta_{n-1}>0$、每个连接点的形状参数 $r_j>0$ 以及每段的 $(\\lambda_j,\\mu_j)$。第 $j$ 段的 Bézier 点为 $\\mathbf b_{3j}..\\mathbf b_{3j+3}$：其中两个位于边 $\\mathbf d_{j+1}\\mathbf d_{j+2}$ 上，连接点按 $C^1$ 比例位于相邻两个内 Bézier 点之间：',
  's21.algo.result':
    '所得曲线在整体参数下 $C^1$、在每个连接点处 $G^2$，对任意 $r$、λ、μ 都成立。$\\lambda=\\mu=0$、$r=1$ 时它就是以 Δ 为节点间距的 $C^2$ 三次 B 样条。参数 $r$（即 Böhm 的 γ）在连接点处调整形状；λ 与 μ 在曲线段内部调整形状——它们增大时曲线被拉向该段的内 Bézier 点。',
  's21.err4.title': '连接点公式中的 λ、μ 分属两个曲线段',
  's21.err4.why':
    '对两段曲线而言，论文中的 $\\lambda_2$ 属于第二段，$\\mu_1$ 属于第一段。在样条中，每个连接点需要前一段的 $\\mu_{j-1}$ 与后一段的 $\\lambda_j$。如果各段参数不同而连接点仍用一对全局参数来放置，连接点仍然共线（$G^1$），但 $C^1$ 与 $G^2$ 被破坏。',
  's21.fig.caption':
    'Gamma 样条及其 Bézier 点（各段控制网格，蓝色）与曲率。参数组 A–C 只有第 1、2 段的 λ 不同（0、1、3）；连接点处的标记给出内核实测的连续性——无论滑块如何设置，处处 $G^2$。曲线段与连接点滑块编辑所选的曲线段与连接点（勾选“同时设置”可一次编辑全部）。',
  's21.fig.example': '第 1–2 段的 λ = 0, 1, 3',
  's21.fig.bspline': 'λ = μ = 0，r = 1：三次 B 样条',
  's21.examples': '论文的例 1 与例 2（图 2-6 至图 2-9）展示 λ、μ 在单段曲线上的作用，即 §1.1 的图形。',

  's22.title': '含 β₁、β₂、λ、μ 的 Beta 样条',
  's22.intro':
    'Beta 样条用另一种方式达到 $G^2$：不是几何构造，而是用带两个形状参数 $\\beta_1$（偏移）与 $\\beta_2$（张力）的代数约束把两段三次曲线连接起来。论文对 λμ-B 曲线段求解这些约束，再把解还原为控制多边形上的几何构造。',
  's22.constraints.title': 'Beta 约束（2.2.1）',
  's22.constraints.p': '若存在 $\\beta_1>0$ 与 $\\beta_2$ 使得下式成立，则接在 $\\mathbf S_0$ 之后的曲线段 $\\mathbf S_1$ 在连接点处 $G^2$：',
  's22.solve':
    '设 $\\mathbf S_0$ 的控制顶点为 $\\mathbf P_0..\\mathbf P_3$、参数为 $(\\lambda_1,\\mu_1)$，$\\mathbf S_1$ 的控制顶点为 $\\mathbf P_3..\\mathbf P_6$、参数为 $(\\lambda_2,\\mu_2)$。代入端点导矢 (2-6)，第二个约束确定 $\\mathbf P_4$，第三个约束确定 $\\mathbf P_5$：',
  's22.err1.title': '第三个约束中应为 β₁²，而非 β₂²',
  's22.err1.why':
    '论文给出的约束本身是对的，但在把 (2-6) 代入约束时以及在结果 (2-8) 中，$\\mathbf S_0\'\'(1)$ 的系数变成了 $\\beta_2^2$。用 $\\beta_2^2$ 时，除非 $\\beta_1^2=\\beta_2^2$，连接点处曲率会跳变：曲线重新参数化后，二阶导矢中的曲率项按速度比的平方缩放，而速度比正是 $\\beta_1$。',
  's22.geom.title': '几何解释',
  's22.geom.p':
    '为了便于多段拼接，论文把 $\\mathbf P_1\\mathbf P_2$ 与 $\\mathbf P_5\\mathbf P_4$ 延长交于点 $\\mathbf E$，它成为控制多边形的一个顶点。这样内 Bézier 点按固定比例分割控制多边形的边，其中',
  's22.err2.title': '应使用不除以 1 + μ 的 γ̃ 形式',
  's22.err2.why':
    '论文把 $\\tilde\\gamma$ 整理成分母中含 $1+\\mu_1$ 的形式。两种形式在都有定义处相等，但 $\\mu_1=-1$ 位于参数范围之内，此时整理后的形式成为 $0\\cdot\\infty$。未化简的形式对任意 μ 都适用。',
  's22.algo.title': '算法（2.2.2）',
  's22.algo.p': '记控制多边形的顶点为 $\\mathbf E_j$，每个连接点的参数为 $\\beta_{1,j},\\beta_{2,j}$，并且——同样地——每个连接点使用前一段的 μ 与后一段的 λ：',
  's22.algo.ends':
    '闭合多边形的所有下标按顶点数取模。对开的（端点固定的）多边形 $\\mathbf d_0..\\mathbf d_{n+2}$，第 $j$ 段使用边 $\\mathbf d_{j+1}\\mathbf d_{j+2}$，第一条边左侧与最后一条边右侧的份额 $g$ 取 0，且 $\\mathbf P_0=\\mathbf d_0$，$\\mathbf P_{3n}=\\mathbf d_{n+2}$。使分母为零的参数（例如 $\\beta_1=1$、$\\lambda=\\mu=0$、$\\beta_2=-4$）不存在对应的样条，应用会给出提示。',
  's22.err3.title': '推导与算法中的笔误',
  's22.err3.why':
    '在导出 $\\tilde\\gamma$ 的分解中，第三个向量应为 $\\mathbf P_2-\\mathbf P_1$（印作 $\\mathbf P_7-\\mathbf P_1$；其系数 $c=-1$、$d=0$ 是对的）。2.2.2 的算法未加说明地把 $\\mathbf d_i$ 改记为 $\\mathbf E_i$，各处下标范围互不一致，所有连接点用同一对 $\\lambda_2,\\mu_1$，也没有给出端点条件；上面的公式补全了这些。',
  's22.reduction':
    '当 $\\beta_1=1$、$\\beta_2=0$、$\\lambda=\\mu=0$ 时 $g=k=1$：各边被三等分，连接点为中点，曲线就是均匀三次 B 样条。一般情况下样条是 $G^2$ 而非 $C^2$ 的——参数导矢在连接点处按因子 $\\beta_1$ 跳变：这是几何连续而非参数连续。',
  's22.fig.caption':
    '高度交替的六边形上的闭合 Beta 样条：参数组 A 同时取 β₁ ≠ 1、β₂ ≠ 0 与 μ = −1，参数组 B 为同一多边形上的均匀三次 B 样条（全部取默认值）。曲率梳（橙色）与曲率图表明曲率在每个连接点处都连续。滑块编辑所选的曲线段与连接点。',
  's22.fig.closed': '闭合六边形',
  's22.fig.open': '开多边形',

  's31.title': '带形状参数的球面 Bézier 曲线',
  's31.intro':
    '第三章从 $\\mathbb R^3$ 转到单位四元数构成的单位球面 $S^3$，其上的曲线描述光滑变化的朝向（关键帧动画、机器人运动）。思路是：把带形状参数的基函数所定义的曲线写成反复线性插值的形式，再把每次线性插值换成球面线性插值。',
  's31.gb.title': '3.1.1 广义 Bernstein 基函数',
  's31.gb.p':
    '参考文献 [13] 给出一种含 $n$ 个参数 $\\lambda_1..\\lambda_n$ 的 $n$ 次基函数。记 $C_n^i$ 为组合数，$m=\\lceil n/2\\rceil$（论文记作 $[n/2]$，定义为不小于 $n/2$ 的最小整数）：',
  's31.gb.err1.title': '式 (3-1) 的中间一行',
  's31.gb.err1.why':
    '印刷的中间函数把 $\\lambda_{\\lceil n/2\\rceil}$ 重复了三次（排印错误），这样函数之和不可能为 1。正确的中间函数含 $+\\lambda_{m+1}t$，论文自己的 $n=3$ 情形 (3-5) 就是证明：其中 $B_2^3$ 含 $+\\lambda_3t$。',
  's31.gb.range': '参数全为零时即 Bernstein 基。函数非负当且仅当参数位于下面的长方体内（论文给出的范围是精确的）：',
  's31.gb.n3': '球面上用到的 $n=3$ 情形：',
  's31.gb.elevation': '关键恒等式：曲线 $\\sum\\mathbf P_iB_i^n$ 是一条 $n+1$ 次普通 Bézier 曲线，其控制顶点位于控制多边形的各边上：',
  's31.gb.err2.title': '四次展开式在两端交换了 t 与 1 − t',
  's31.gb.err2.why':
    '论文的展开式中 $\\mathbf Q_0$ 乘以 $t^4$，$\\mathbf Q_4$ 乘以 $(1-t)^4$；这样 $\\mathbf P(0)$ 将等于 $\\mathbf Q_4=\\mathbf P_3$。中间各项以及 $\\mathbf Q_1,\\mathbf Q_2,\\mathbf Q_3$ 的表达式是对的。',
  's31.gb.symmetry':
    '当所有权值 $w_k$ 都在 $[0,1]$ 中——恰好就是参数范围——曲线就是位于控制多边形各边上的点所定义的 Bézier 曲线，这同时解释了凸包性与形状调控：$\\lambda_k$ 使 $\\mathbf Q_k$ 沿边 $\\mathbf P_{k-1}\\mathbf P_k$ 滑动。对奇数 $n$，控制多边形反向会使中间参数变号：$B_i(t;\\lambda_1,\\lambda_2,\\lambda_3)=B_{3-i}(1-t;\\lambda_3,-\\lambda_2,\\lambda_1)$。',
  's31.gb.fig.caption':
    '$\\mathbb R^3$ 中的广义 Bernstein 曲线。可改变次数 $n$（控制多边形随之重新采样）与各参数；图表显示每个 $B_i$ 及其和。第一个选项为 $n=3$、$\\lambda_2=-3,0,3$；第二个为 $n=5$、$\\lambda=(1,-4,6,-2,1)$，并与 Bernstein 曲线对比。',
  's31.gb.fig.n3': 'n = 3：λ₂ = −3, 0, 3',
  's31.gb.fig.n5': 'n = 5',
  's31.sb.title': '3.1.2 算法 1：S³ 上的曲线',
  's31.sb.quat':
    '四元数记作 $q=(w,x,y,z)=w+x\\mathbf i+y\\mathbf j+z\\mathbf k$，按 Hamilton 规则相乘（$\\mathbf i\\mathbf j=\\mathbf k$，$\\mathbf j\\mathbf k=\\mathbf i$，$\\mathbf k\\mathbf i=\\mathbf j$）；单位四元数构成 $S^3$。单位四元数可写成 $q=(\\cos\\theta,\\mathbf n\\sin\\theta)=\\exp(\\mathbf n\\theta)$，$\\ln q=(0,\\mathbf n\\theta)$，$q^u=\\exp(u\\ln q)$。这里 $S^3$ 上的点就是点，而不是旋转：$q$ 与 $-q$ 是不同的点，不做半球翻转。',
  's31.sb.slerp': '$S^3$ 上两点间的最短路径是大圆劣弧，由球面线性插值给出（θ 为 $\\mathbf Q_1$ 与 $\\mathbf Q_2$ 的夹角）：',
  's31.sb.err1.title': '球面线性插值公式中的两处笔误',
  's31.sb.err1.why':
    '(3-3) 中第二个系数应为 $\\sin(t\\theta)/\\sin\\theta$；印刷的 $\\sin\\theta/\\sin\\theta$ 与 $t$ 无关。(3-4) 的第二种形式应为 $(\\mathbf Q_1\\mathbf Q_2^{-1})^{1-t}\\mathbf Q_2$：令 $R=\\mathbf Q_1\\mathbf Q_2^{-1}$，则 $\\mathbf Q_1=R\\mathbf Q_2$，$\\mathbf Q_1(\\mathbf Q_1^{-1}\\mathbf Q_2)^t=R\\mathbf Q_2(\\mathbf Q_2^{-1}R^{-1}\\mathbf Q_2)^t=R^{1-t}\\mathbf Q_2$。',
  's31.sb.algo':
    '由于 $\\sum\\mathbf P_iB_i^n$ 是升阶后控制顶点 $\\mathbf Q_k$ 的 Bézier 曲线，可以对它们用 de Casteljau 算法求值。算法 1 在球面上正是这样做的：升阶点变为沿各边的球面线性插值，de Casteljau 的每一步都变为球面线性插值。',
  's31.sb.err2.title': '第 1 步漏掉了最后一个升阶点',
  's31.sb.err2.why':
    '$n+1$ 次 de Casteljau 算法需要 $n+2$ 个点。论文第 1 步只计算了 $\\mathbf Q^0_0..\\mathbf Q^0_3$，漏掉了最后一个 $\\mathbf Q^0_4=\\mathbf P_3$（一般地 $\\mathbf Q^0_{n+1}=\\mathbf P_n$）；没有它，曲线就不会终止于 $\\mathbf P_3$。$\\mathbf Q^0_3$ 的权值 $(1-\\lambda_3)/4$ 印刷无误。',
  's31.sb.err3.title': '嵌套形式的表达式',
  's31.sb.err3.why':
    '$\\mathbf Q_{1,0}(t)=\\operatorname{Slerp}(\\mathbf P_0,\\mathbf Q^0_1,t)$ 必须依赖于 $t$：其指数为 $(3+\\lambda_1)t/4$。在 $\\mathbf Q_{1,2}$ 中，因子 $(\\mathbf Q^0_2)^{-1}\\mathbf Q^0_3$ 含有 $(\\mathbf P_1^{-1}\\mathbf P_2)^{1-(3+\\lambda_2)/6}=(\\mathbf P_1^{-1}\\mathbf P_2)^{(3-\\lambda_2)/6}$，而不是 $(3-2\\lambda_2)/6$。',
  's31.sb.props':
    '单位四元数的球面线性插值仍是单位四元数，所以曲线位于 $S^3$ 上；它插值 $\\mathbf P_0$ 与 $\\mathbf P_n$，并且位于控制顶点的线性张成空间中。由第一次与最后一次球面线性插值的导数（Kim 等人的公式，(3-7)），当 $n\\ge2$ 时端点切矢为',
  's31.sb.n1':
    '对 $n=1$，$t=1$ 处的切矢是 $(1-\\lambda_1)\\,\\mathbf P_1\\ln(\\mathbf P_0^{-1}\\mathbf P_1)$，而不是 $(n+\\lambda_n)$：只有一个参数时一次基为 $B_0=(1-t)(1-\\lambda_1t)$、$B_1=t(1+\\lambda_1-\\lambda_1t)$，$B_1\'(1)=1-\\lambda_1$。一般公式对 $n\\ge2$ 成立（论文只讨论了 $n=3$）。',
  's31.sb.shoemake':
    '所有 $\\lambda_i=0$ **并不**给出 $\\mathbf P_0..\\mathbf P_n$ 的 Shoemake 球面 Bézier 曲线，而是给出对升阶后控制顶点做 Shoemake 构造所得的、高一次的曲线。在 $\\mathbb R^3$ 中两者是同一条曲线；在球面上升阶与球面线性插值不可交换，除非所有控制顶点位于同一大圆上，两者并不相同。',
  's31.sb.examples':
    '论文的例 1 与例 2 取第四个分量为 0 的四个控制顶点，这样曲线留在这个二维球面上，去掉第四个分量即可画出（“w = 0”视图）；每个例子画出 A–D 四组参数。例 1 的 B、D 组与例 2 的 D 组超出了参数范围：它们的权值 $w_k$ 不在 $[0,1]$ 中，球面线性插值延伸到边之外。图形照样绘制并给出警告。',
  's31.sb.err4.title': '正文与图注给出的参数组不同',
  's31.sb.err4.why':
    '例 1 的 B 组在正文中为 $(-1,2,1.6)$，在图 1(a) 的图注中为 $(-1.2,-1,6)$；例 2 的 B 组在正文中为 $(1,-2,1)$，在图 1(b) 的图注中为 $(1,-2,-1)$。无法判断实际绘制的是哪一组，因此图形两者都提供，并加以标注。',

  's31.fig.caption':
    '论文例 1 与例 2 上的算法 1，采用“w = 0”视图（对这些曲线去掉第四个分量是精确的）。A–D 四组参数按图 1 叠加显示；按钮选择 B 组采用哪一种读法。勾选网格可看到升阶点 $\\mathbf Q^0_k$ 随滑块沿各边滑动；也可以试试球极投影。',
  's31.fig.ex1text': '例 1，B 组按正文',
  's31.fig.ex1caption': '例 1，B 组按图注',
  's31.fig.ex2text': '例 2，B 组按正文',
  's31.fig.ex2caption': '例 2，B 组按图注',

  's32.title': 'S³ 上的样条曲线插值',
  's32.intro': '为了在球面上插值数据点 $\\mathbf q_0..\\mathbf q_m$，把算法 1 的三次曲线首尾相接，每段有自己的三个参数。连接点处至少要 $G^1$。',
  's32.thm.title': '定理 1：G¹ 光滑拼接',
  's32.thm.p':
    '设曲线 $\\mathbf P$（控制顶点 $\\mathbf P_0..\\mathbf P_3$，最后一个参数 $\\lambda_3^P$）之后接曲线 $\\mathbf Q$（控制顶点 $\\mathbf Q_0..\\mathbf Q_3$，第一个参数 $\\lambda_1^Q$）。由端点切矢 (3-8)、(3-9)，$\\mathbf Q_0=\\mathbf P_3$ 且 $\\mathbf Q\'(0)=\\mu\\,\\mathbf P\'(1)$（$\\mu>0$）成立当且仅当',
  's32.thm.meaning': '几何意义：$\\mathbf P_2$、$\\mathbf P_3=\\mathbf Q_0$、$\\mathbf Q_1$ 位于同一大圆上，连接点把弧 $\\mathbf P_2\\mathbf Q_1$ 分成的比例为',
  's32.thm.note':
    '定理按原文是正确的。它要求弧 $\\mathbf P_2\\mathbf Q_1$ 短于 π，且 $\\lambda_3^P,\\lambda_1^Q>-3$（使两个端点切矢都不为零）。注意 $\\lambda_3$ 属于第一条曲线，$\\lambda_1$ 属于第二条。',
  's32.spline.title': '构造样条',
  's32.spline.p':
    '论文用 Catmull–Rom 型四元数样条（其参考文献 [39]）的大圆运算构造内 Bézier 点：Double 把 $\\mathbf p$ 沿大圆关于 $\\mathbf q$ 作反射，Bisect 取弧的中点。对每个数据点：',
  's32.spline.roles':
    '因此 $\\mathbf v_i$ 位于 $\\mathbf q_i$ 之后（朝向 $\\mathbf q_{i+1}$），$\\boldsymbol\\omega_i$ 位于其前；若交换两者的角色，大多数曲线段会反向出发。重复端点 $\\mathbf q_{-1}=\\mathbf q_0$、$\\mathbf q_{m+1}=\\mathbf q_m$ 是论文建议的做法（“端节点重复选取”）；此时 $\\mathbf v_0$ 是第一段弧的中点，$\\boldsymbol\\omega_m$ 是最后一段弧的中点。',
  's32.spline.g1': '由于 $\\mathbf q_i$ 是弧 $\\boldsymbol\\omega_i\\mathbf v_i$ 的中点，三点位于同一大圆上，定理 1 在每个连接点处对任意参数都成立，切矢长度之比为',
  's32.mu.note':
    '论文把 $\\mu=(\\lambda_1+3)/(\\lambda_3+3)$ 说成是“为使算法简单”而作的选取。在中点构造下它并不是选择，而是结果：连接点平分该弧，定理 1 随之恰好给出这个 μ，其中 $\\lambda_1$ 属于后一段，$\\lambda_3$ 属于前一段。每段参数任意取值都是 $G^1$ 的；若要 $C^1$，还需 $\\lambda_1^{(i)}=\\lambda_3^{(i-1)}$ 且节点间距匹配。',
  's32.spline.knots': '节点由累加弦长法得到；它们只改变曲线的参数化。第 $i$ 段的局部参数为',
  's32.spline.scale': '应用多了一个论文中没有的参数——作用于内 Bézier 点的切矢比例 $s$（$s=1$ 即论文的构造；$s=1/3$ 给出 Catmull–Rom 大小的切矢，约为三分之一长）：',
  's32.spline.shoemake':
    '论文指出，当所有形状参数取 0 时，其参考文献 [31]（Shoemake）中的样条曲线是特例。如 §3.1.2 所述，这对升阶后的构造成立，而不是对同样四个点上的 Shoemake 三次曲线成立。',
  's32.example':
    '论文的例 3 插值六个数据点（第四个分量同样为 0），画出“采用不同参数”的 A、B、C 三条曲线，但没有给出参数值。图中的参数组是我们自拟的，取在参数范围内以显示效果；每条曲线都经过全部六个点。',

  's32.fig.caption':
    '经过例 3 六个数据点的 G¹ 样条（A–C 组参数为我们自拟），旁边是朝向视图：一个由 $q(t)$ 转动的刚体。点击播放或拖动 t；滑块作用于所选曲线段（或全部曲线段），$s$ 为切矢比例。图表显示角速度 $|\\omega(t)|$，它一般在连接点处跳变——样条是 $G^1$ 而非 $C^1$ 的。第二个选项插值六个朝向。',
  's32.fig.ex3': '例 3',
  's32.fig.keyframes': '朝向关键帧',

  's34.title': '累积基四元数曲线',
  's34.intro': '3.4 节用另一种方式把 λμ-B 曲线推广到球面上，即借助累积基函数（依照 Kim、Kim 与 Shin 的方法）。在 $\\mathbb R^3$ 中，把曲线改写为控制顶点之差的形式：',
  's34.sphere': '在球面上，差 $\\mathbf p_i-\\mathbf p_{i-1}$ 变为从 $\\mathbf q_{i-1}$ 到 $\\mathbf q_i$ 的旋转 $\\boldsymbol\\omega_i=\\ln(\\mathbf q_{i-1}^{-1}\\mathbf q_i)$，和变为指数的乘积：',
  's34.cumulative': '其中 λμ-B 基的累积函数为',
  's34.err1.title': '内层求和应从乘积的下标开始',
  's34.err1.why':
    '印刷的公式在乘积内部又用 $i$ 作求和下标；在 $\\mathbb R^3$ 的推导中，$\\Delta\\mathbf p_2$ 的系数印作 $\\sum_{i=1}^3b_{i,3}$，而前一行是 $b_2+b_3$。与 $\\boldsymbol\\omega_i$ 对应的累积函数是 $\\tilde B_i=\\sum_{j=i}^3b_j$。',
  's34.deriv.title': '导数',
  's34.deriv.p': '每个因子 $E_i$ 与它自己的 $\\boldsymbol\\omega_i$ 可交换，但与其他的不可交换，所以乘积的导数是若干保持原顺序的乘积之和：',
  's34.err2.title': '印刷的导数公式丢掉了指数因子',
  's34.err2.why':
    '论文的 $\\mathbf q\'(t)=\\mathbf q_0\\sum_i\\boldsymbol\\omega_i\\tilde B_i\'(t)$ 只在 $t=0$ 时正确，此时所有 $E_i=1$。对 $t>0$，它漏掉了每一项两侧的因子 $E_1,E_2,E_3$；即使所有 $\\boldsymbol\\omega_i$ 都可交换，导数也应是 $\\mathbf Q(t)\\sum_i\\boldsymbol\\omega_i\\tilde B_i\'(t)$ 而不是 $\\mathbf q_0\\sum_i\\dots$。在例 1 的数据上，印刷公式的误差可达 6（按 $d\\mathbf q/dt$ 的长度计）。其 $\\mathbf q\'\'$ 与 $\\mathbf q^{(n)}$ 同样有误。',
  's34.ends': '不过它的端点切矢是对的：在 $t=0$ 与 $t=1$ 处只有一个累积函数的导数不为零（$\\tilde B_1\'(0)=3+\\lambda$，$\\tilde B_3\'(1)=3+\\mu$），于是',
  's34.span':
    '与算法 1 不同，这条曲线不在其控制顶点的张成空间中：对例 1 的控制顶点（第四个分量为 0），它偏离那个二维球面最多约 0.08，因此去掉第四个分量的“w = 0”视图对它只是近似——球极投影才能如实显示。论文提到了一个相关的局限：控制顶点位于二维球面上，而曲线位于 $S^3$ 中。',
  's34.fig.caption':
    '例 1 控制顶点上取四组 (λ, μ) 的累积基曲线。球极投影如实显示它；去掉第四个分量的“w = 0”视图对这条曲线只是近似（被去掉的分量可达约 0.08）。图表显示按更正后的导数计算的 $|\\omega(t)|=|q^{-1}q\'|$。',
  's34.fig.stereo': '球极投影视图',
  's34.fig.w0': '“w = 0”视图（此处为近似）',
};
