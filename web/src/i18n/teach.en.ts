/**
 * The teaching page's prose, English. `$…$` is inline TeX, `**…**` bold (see
 * web/src/teach/render.ts); `tex.*` are words used inside display formulas (`\T{key}`).
 */
export const TEACH_EN = {
  // Page chrome
  'page.title': 'Shape Splines — a guided tour of the thesis',
  'page.heading': 'Splines with shape parameters in R³ and on S³',
  'page.lead':
    'This page walks through Zhao Jiehan’s master’s thesis “Research on spline curves with parameters in the Euclidean space R³ and the unit sphere S³” (Nanchang Hangkong University, 2016; supervisor Yang Jun), section by section and in our own words. Every section has a live figure — the same viewer as the app, with a few of its controls — and a link that opens exactly that figure in the app.',
  'page.errata':
    'Where the printed thesis is wrong, a red box says so: what the thesis prints, the correct formula, and why. The corrections were checked symbolically and numerically, and every figure computes with the corrected formulas.',
  'page.howto':
    'In a figure, drag a control point to move it, drag the background to turn the view and scroll to zoom. The sliders change the shape parameters; a slider’s label shows the range in which the basis is non-negative, and the thesis’s stated range where it differs.',
  'page.toc': 'Contents',
  'page.openInApp': 'Open this figure in the app ↗',
  'page.figure': 'Figure {n}',
  'page.erratum': 'Erratum',
  'page.printed': 'The thesis prints',
  'page.corrected': 'Correct',
  'page.note': 'Remark',
  'page.show': 'Show:',
  'page.loading': 'The figure starts when it scrolls into view…',
  'page.figureError': 'This figure could not start: {message}',
  'page.footer': 'Shape Splines computes every curve in WebAssembly (Rust); the formulas are typeset with KaTeX. Nothing on this page is loaded from the network.',

  // Words inside display formulas
  'tex.type1': 'type 1:',
  'tex.bothSharp': 'both types, sharp',
  'tex.cubic': 'cubic:',
  'tex.quartic': 'quartic:',
  'tex.onePair': 'one pair for the whole spline',
  'tex.joint': 'joint',
  'tex.incoming': 'incoming segment',
  'tex.outgoing': 'outgoing segment',
  'tex.inText': 'text',
  'tex.inCaption': 'caption',
  'tex.segment': 'segment',

  // 1.1
  's11.title': 'The λμ-B basis',
  's11.intro':
    'Once its four control points are fixed, a cubic Bézier curve is fixed: the Bernstein basis has no free parameter. The λμ-B basis (reference [14] of the thesis) adds two, λ acting at the start of the curve and μ at its end:',
  's11.curve': 'The curve with control points $\\mathbf P_0,\\dots,\\mathbf P_3$ is formed as for Bézier curves:',
  's11.propsTitle': 'Properties',
  's11.prop.unity': '**Partition of unity:** $\\sum_i b_i(t)\\equiv1$ for every λ and μ, so the curve is an affine combination of its control points.',
  's11.prop.range':
    '**Non-negativity:** every $b_i\\ge0$ on $[0,1]$ exactly when $\\lambda,\\mu\\in[-3,1]$. Each $b_i$ is $t^a(1-t)^c$ times a factor linear in $t$, so it suffices to check that factor at $t=0$ and $t=1$: $1-\\lambda\\ge0$ and $3+\\lambda\\ge0$. In this range the curve stays in the convex hull of its polygon.',
  's11.prop.ends': '**End points:** $b_i(0)=\\delta_{i0}$ and $b_i(1)=\\delta_{i3}$, so $\\mathbf P(0)=\\mathbf P_0$ and $\\mathbf P(1)=\\mathbf P_3$.',
  's11.prop.monotone':
    '**How the parameters act:** for fixed $t$, $\\partial b_0/\\partial\\lambda=-t(1-t)^3\\le0$ and $\\partial b_1/\\partial\\lambda=t(1-t)^3\\ge0$. Increasing λ moves weight from $\\mathbf P_0$ to $\\mathbf P_1$ and pulls the curve towards $\\mathbf P_1$; in the same way μ moves weight from $\\mathbf P_3$ to $\\mathbf P_2$.',
  's11.prop.symmetry': '**Symmetry:** for $\\lambda=\\mu$, $b_i(t)=b_{3-i}(1-t)$: reversing the polygon reverses the curve.',
  's11.prop.bernstein': '**Reduction:** $\\lambda=\\mu=0$ gives the cubic Bernstein basis; the ordinary Bézier curve is the special case.',
  's11.derivs': 'Differentiating at the ends gives the tangents and second derivatives that all of Chapter 2 is built on (the thesis’s equation 2-6, correct as printed):',
  's11.derivsMeaning':
    'The end tangents point along the first and last legs of the polygon, as for a Bézier curve, but their lengths carry the factors $3+\\lambda$ and $3+\\mu$. At $\\lambda=-3$ the tangent at $\\mathbf P_0$ vanishes; at $\\lambda=1$ it is $4/3$ of the Bézier tangent.',
  's11.genBernstein':
    'The λμ-B basis is the generalized Bernstein basis of §3.1.1 for $n=3$ with $(\\lambda_1,\\lambda_2,\\lambda_3)=(\\lambda,0,\\mu)$ — which is how Chapter 3 can take it to the sphere.',
  's11.fig.caption':
    'The λμ-B curve as in the thesis’s Figures 2-6 to 2-9 (the polygons are ours: the thesis prints no coordinates). The parameter sets A, B, C are drawn together; pick the set to edit, move λ and μ, drag the control points. The plot shows the basis functions of the set being edited and their sum (dashed, identically 1).',
  's11.fig.lambda': 'λ = 0, 1, 3',
  's11.fig.mu': 'μ = 0, 1, 3',
  's11.fig.spatial': 'Spatial polygon',
  's11.fig.flat': 'λ = μ = −3',
  's11.outsideRange':
    'The thesis’s figures use λ = 3 and μ = 3, outside $[-3,1]$: then $b_0=(1-3t)(1-t)^3<0$ for $t>1/3$, and the curve is no longer guaranteed to stay in the convex hull of its polygon. The figure draws it anyway, with a warning; watch the basis plot dip below zero.',

  // 1.2
  's12.title': 'Other bases with shape parameters',
  's12.intro':
    'Chapter 1 surveys four more ways of putting shape parameters into a basis. Two are Bézier-like — the curve interpolates its end points (Wu et al., Wu–Xia); two are B-spline-like — each segment blends a few consecutive control points and has its own λ (Liu–Tan, Xu–Wang). One figure at the end of the section shows all of them; the errata are given where they occur.',
  's12.wu.title': '1.2.1 Wu et al.: two extensions of the quartic Bernstein basis',
  's12.wu.p':
    'Reference [12] extends the quartic Bernstein basis with one parameter λ in two different ways, $b$ and $u$. Both have five functions, like the quartic basis, but they are polynomials of degree five (as the section title says):',
  's12.wu.props':
    'Both sum to 1 for every λ, both are symmetric ($B_i(t)=B_{4-i}(1-t)$), both are the quartic Bernstein basis at $\\lambda=0$, and their curves $\\sum\\mathbf P_iB_i$ interpolate $\\mathbf P_0$ and $\\mathbf P_4$ with $\\mathbf P\'(0)=(4+\\lambda)(\\mathbf P_1-\\mathbf P_0)$. (The fourth function of type 2 is printed $u_{3,3}$; it is $u_{3,4}$.)',
  's12.wu.err.title': 'Type 1 is not non-negative for every λ',
  's12.wu.err.why':
    'Every function is $t^a(1-t)^c$ times a factor linear in $t$, which is non-negative on $[0,1]$ exactly when it is at both ends. The end values are $1$, $1-\\lambda$, $4\\pm\\lambda$ and $6\\pm\\lambda$, so both types need $-4\\le\\lambda\\le1$. For type 1 the thesis allows every $\\lambda\\in\\mathbb R$: at $\\lambda=2$, $b_0=(1-2t)(1-t)^4$ is negative for $t>1/2$, and at $\\lambda=-5$, $b_1$ is negative near $t=0$.',
  's12.wu.note':
    'Both types are special cases of the Wu–Xia basis below with $n=4$: type $b$ is $\\lambda_1=\\mu_1=\\lambda$, $\\lambda_2=\\mu_2=\\lambda/2$, and type $u$ is $\\lambda_1=\\mu_1=\\lambda$, $\\lambda_2=\\mu_2=-\\lambda/2$.',
  's12.wx.title': '1.2.2 Wu–Xia: one parameter per control point',
  's12.wx.p':
    'Reference [15] gives the control points their own parameters: $\\lambda_i$ pulls the curve towards $\\mathbf P_i$, $\\mu_i$ towards $\\mathbf P_{n-i}$, so the shape can be changed locally as well as globally. With $B_{i,n}$ the Bernstein polynomials and $n=2m$:',
  's12.wx.range':
    'The functions are non-negative exactly on the box $-(n+1-i)\\le\\lambda_i,\\mu_i\\le i$ (the thesis’s condition is sharp). All parameters zero give the Bernstein basis, and the end tangents are $(n+\\lambda_1)(\\mathbf P_1-\\mathbf P_0)$ and $(n+\\mu_1)(\\mathbf P_n-\\mathbf P_{n-1})$.',
  's12.wx.err1.title': 'The middle function has $+\\mu_m t$',
  's12.wx.err1.why':
    'With the printed minus sign the functions do not sum to 1: the sum is $1-2\\mu_m t\\,B_{m,2m}(t)/(m+1)$. With the plus sign the μ terms cancel in pairs, like the λ terms, and the partition of unity holds.',
  's12.wx.err2.title': 'Odd degree: $i$ stops at $m$, and $\\lambda_{m+1}=-\\mu_{m+1}$ is needed',
  's12.wx.err2.why':
    'For $n=2m+1$ the thesis lets $i$ run to $m+1$, which would define $b_m$ and $b_{m+1}$ twice, once from each side. With $i=0,\\dots,m$ every function is defined once. The two middle functions then contain $-\\lambda_{m+1}X$ and $-\\mu_{m+1}X$ with the same $X=C_{2m+1}^m\\,t^{m+1}(1-t)^{m+1}/(m+1)$, so the functions sum to 1 only when $\\lambda_{m+1}=-\\mu_{m+1}$; the thesis lists that condition only among the ranges.',
  's12.lt.title': '1.2.3 Liu–Tan: extending the quadratic B-spline',
  's12.lt.p':
    'Reference [17] blends three consecutive control points $\\mathbf d_i,\\mathbf d_{i+1},\\mathbf d_{i+2}$ into one segment, with one parameter λ per segment. The thesis calls both of its definitions cubic; the second one is quartic. With the corrected middle function (see below):',
  's12.lt.segments':
    'Segment $i$ is $b_0(u)\\mathbf d_i+b_1(u)\\mathbf d_{i+1}+b_2(u)\\mathbf d_{i+2}$. It runs from the midpoint of $\\mathbf d_i\\mathbf d_{i+1}$ to the midpoint of $\\mathbf d_{i+1}\\mathbf d_{i+2}$, with end tangents along the legs scaled by $(2+\\lambda)/2$ (cubic) or $(3+\\lambda)/2$ (quartic). Neighbouring segments are therefore $C^1$ when their λ agree and $G^1$ whenever both factors are positive. At $\\lambda=0$ the cubic form is the uniform quadratic B-spline; the quartic form at $\\lambda=0$ equals the cubic one at $\\lambda=1$, and its curvature vanishes at every joint — which makes it $G^2$ for any λ.',
  's12.lt.err1.title': 'The quartic middle function has u(1−u), not u²',
  's12.lt.err1.why':
    'With the printed $-2\\lambda u^2$ the three functions sum to $1+\\lambda u^2(u-1)(2u-1)$ instead of 1. The form $-2\\lambda u(1-u)$ restores both the partition of unity and the symmetry $b_i(u)=b_{2-i}(1-u)$.',
  's12.lt.err2.title': '−2 ≤ λ ≤ 1 is sufficient, not the sharp range',
  's12.lt.err2.why':
    'Non-negativity holds on a larger interval. Put $x=u(1-u)\\in[0,\\tfrac14]$. The cubic middle function $\\tfrac12[1+(2+\\lambda)x]$ is non-negative iff $\\lambda\\ge-6$. The quartic one is $\\tfrac12[1+(3+\\lambda)x-2\\lambda x^2]$; for $\\lambda<-3$ the bracket has its minimum $1+(3+\\lambda)^2/(8\\lambda)$, which is $\\ge0$ iff $\\lambda^2+14\\lambda+9\\le0$, i.e. $\\lambda\\ge-7-2\\sqrt{10}$. The thesis’s bound $-2$ still matters, for another reason: below it the cubic’s joint tangent factor $(2+\\lambda)/2$ vanishes or turns negative and the joints lose $G^1$. The sliders show both ranges.',
  's12.xw.title': '1.2.4 Xu–Wang: extending the uniform cubic B-spline',
  's12.xw.p': 'Reference [18] blends four consecutive control points with a local parameter λ, in a cubic and a quartic form (corrected as explained below):',
  's12.xw.props':
    'Both sum to 1 and are symmetric, $b_i(t)=b_{3-i}(1-t)$. The cubic form at $\\lambda=1$ and the quartic form at $\\lambda=0$ are the uniform cubic B-spline basis. Neighbouring segments meet $C^1$ when their λ agree, and $G^1$ whenever the tangent factors $(2+\\lambda)/6$ (cubic) or $(3+\\lambda)/6$ (quartic) are positive; with a common λ the quartic form is even $G^2$, the cubic one only at $\\lambda=1$. (The quartic’s last function is printed $b_3^3$; it is $b_3^4$.)',
  's12.xw.err1.title': 'The cubic’s first function is (1 − λt)(1 − t)²/6',
  's12.xw.err1.why':
    'The printed $(1-\\lambda)(1-t)^2/6$ is not a partition of unity: the four functions then sum to $1-\\lambda(1-t)^3/6$. With $(1-\\lambda t)$ the sum is 1, $b_0(t)=b_3(1-t)$ as the symmetry requires, and $\\lambda=1$ gives the B-spline.',
  's12.xw.err2.title': '−2 ≤ λ ≤ 1 is sufficient, not the sharp range',
  's12.xw.err2.why':
    'For $\\lambda<-2$ the minimum of $6b_1=4-(7-\\lambda)t^2+(4-\\lambda)t^3$ on $[0,1]$ is $4-4(7-\\lambda)^3/\\big(27(4-\\lambda)^2\\big)$, non-negative down to the root $-2-6\\sqrt3\\cos(\\pi/18)\\approx-12.2344$ of $\\lambda^3+6\\lambda^2-69\\lambda+89$; for the quartic form the bound is $\\approx-16.2720$. As for Liu–Tan, $-2$ is where the cubic’s joint tangents $(2+\\lambda)/6$ vanish.',
  's12.fig.caption':
    'One figure for the whole section: choose a basis. The Bézier-like curves (Wu, Wu–Xia) have five control points, the B-spline-like ones seven with one λ per segment (the slider sets all segments of the edited set). Every choice overlays a few parameter values. For Liu–Tan cubic, λ = −4 keeps the basis non-negative but reverses the joint tangents — look at the joint badges; for the quartic forms, λ = −10 and λ = −8 lie outside the thesis’s $[-2,1]$ but inside the sharp range.',
  's12.fig.wu_b': 'Wu, type b',
  's12.fig.wu_u': 'Wu, type u',
  's12.fig.wu_xia': 'Wu–Xia, n = 4',
  's12.fig.liu_tan_cubic': 'Liu–Tan cubic',
  's12.fig.liu_tan_quartic': 'Liu–Tan quartic',
  's12.fig.xu_wang_cubic': 'Xu–Wang cubic',
  's12.fig.xu_wang_quartic': 'Xu–Wang quartic',

  // 2.1
  's21.title': 'Gamma-splines with λ and μ',
  's21.intro':
    'Böhm’s γ-spline builds a $G^2$ piecewise cubic curve directly from a control polygon $\\mathbf d_0,\\mathbf d_1,\\dots$: Bézier points are inserted on the polygon’s edges in prescribed ratios, and a shape parameter $r$ at each joint bends the curve without breaking $G^2$. The thesis replaces the cubic Bézier pieces by λμ-B pieces, each with its own λ and μ. The derivation has two steps.',
  's21.c1.title': 'Step 1: C¹ in a global parameter',
  's21.c1.p':
    'Let the piece $\\mathbf P$ (control points $\\mathbf P_0..\\mathbf P_3$, end parameter $\\mu_1$) be followed by $\\mathbf Q$ ($\\mathbf Q_0=\\mathbf P_3$, start parameter $\\lambda_2$), on a global parameter $u$ with spans $\\Delta_0$ and $\\Delta_1$. By (2-6) the derivatives on both sides of the joint agree when',
  's21.err1.title': 'The left derivative is taken at u = u₁',
  's21.err1.why':
    'The derivative of the first piece at the joint $u_1^-$ is evaluated at $u=u_1$, where the local parameter $(u-u_0)/\\Delta_0$ equals 1. The thesis writes $u=u_0$, although its result $\\mathbf p\'(1)/\\Delta_0$ is the right one.',
  's21.g2.title': 'Step 2: G², and why λ and μ drop out',
  's21.g2.p':
    'Let $h_1$ be the distance of $\\mathbf P_1$ and $h_2$ the distance of $\\mathbf Q_2$ from the common tangent line $\\mathbf P_2\\mathbf Q_1$. By (2-6) the curvatures on the two sides of the joint are',
  's21.g2.free':
    '$G^2$ asks for equal curvatures (with $\\mathbf P_1$ and $\\mathbf Q_2$ on the same side of the tangent, in one plane with it). Substituting the $C^1$ ratio (2-1), the factors $(3+\\mu_1)^2$ and $(3+\\lambda_2)^2$ cancel, and what is left is a condition on triangle areas alone, free of λ and μ:',
  's21.err2.title': 'h₁ and h₂ are the distances of P₁ and Q₂',
  's21.err2.why':
    'The curvature at the end of a cubic depends on how far the second control point from that end lies from the tangent line: $|\\mathbf P\'\\times\\mathbf P\'\'|=6(3+\\mu_1)\\,a_1h_1$ at $t=1$. The thesis calls $h_1$ and $h_2$ the distances of $\\mathbf b_0$ and $\\mathbf b_3$, the outer end points, which do not enter the curvature at the joint.',
  's21.err3.title': 'Equation (2-4) has the wrong sign as a vector identity',
  's21.err3.why':
    '$\\mathbf P_1$ and $\\mathbf Q_2$ lie on the same side of the tangent, so $\\Delta\\mathbf P_1=\\mathbf P_2-\\mathbf P_1$ points towards the tangent line and $\\Delta\\mathbf Q_1=\\mathbf Q_2-\\mathbf Q_1$ away from it: the two cross products are opposite vectors. Read as unsigned triangle areas, as in the condition above, the equation is right.',
  's21.algo.title': 'The algorithm',
  's21.algo.p':
    'Take a polygon $\\mathbf d_0..\\mathbf d_{n+2}$ ($n$ segments), spans $\\Delta_0..\\Delta_{n-1}>0$, a shape parameter $r_j>0$ at each joint and $(\\lambda_j,\\mu_j)$ per segment. Segment $j$ has the Bézier points $\\mathbf b_{3j}..\\mathbf b_{3j+3}$; two of them lie on the edge $\\mathbf d_{j+1}\\mathbf d_{j+2}$, and each joint lies between its neighbouring inner points in the $C^1$ ratio:',
  's21.algo.result':
    'The result is $C^1$ in the global parameter and $G^2$ at every joint, for all $r$, λ and μ. With $\\lambda=\\mu=0$ and $r=1$ it is the $C^2$ cubic B-spline on the knot spacings Δ. The parameter $r$ (Böhm’s γ) shapes the curve at a joint; λ and μ shape it inside a segment, pulling it towards the segment’s inner Bézier points as they grow.',
  's21.err4.title': 'λ and μ in the joint formula belong to the two segments',
  's21.err4.why':
    'For two pieces, the thesis’s $\\lambda_2$ is the second piece’s and $\\mu_1$ the first piece’s. In a spline every joint needs the incoming segment’s $\\mu_{j-1}$ and the outgoing segment’s $\\lambda_j$. Placing the joints with one global pair while the segments’ parameters differ keeps the joints collinear ($G^1$) but breaks $C^1$ and $G^2$.',
  's21.fig.caption':
    'The Gamma-spline with its Bézier points (the segments’ control nets, blue) and its curvature. Sets A–C differ only in λ of segments 1 and 2 (0, 1, 3); the badges at the joints report the continuity the core measures — $G^2$ everywhere, whatever the sliders say. The segment and joint sliders edit the selected segment and joint (switch on “all at once” to edit them all).',
  's21.fig.example': 'λ of segments 1–2 = 0, 1, 3',
  's21.fig.bspline': 'λ = μ = 0, r = 1: the cubic B-spline',
  's21.examples': 'The thesis’s Examples 1 and 2 (Figures 2-6 to 2-9) show what λ and μ do on a single segment; they are the figure of §1.1.',

  // 2.2
  's22.title': 'Beta-splines with β₁, β₂, λ and μ',
  's22.intro':
    'Beta-splines reach $G^2$ another way: instead of a geometric construction, two cubic pieces are joined by algebraic constraints with two shape parameters, $\\beta_1$ (bias) and $\\beta_2$ (tension). The thesis solves these constraints for λμ-B pieces and then turns the solution back into a construction on a control polygon.',
  's22.constraints.title': 'The Beta-constraints (2.2.1)',
  's22.constraints.p': 'A piece $\\mathbf S_1$ following $\\mathbf S_0$ is $G^2$ at the joint if, for some $\\beta_1>0$ and $\\beta_2$,',
  's22.solve':
    'Let $\\mathbf S_0$ have control points $\\mathbf P_0..\\mathbf P_3$ and parameters $(\\lambda_1,\\mu_1)$, and $\\mathbf S_1$ control points $\\mathbf P_3..\\mathbf P_6$ and $(\\lambda_2,\\mu_2)$. With the end derivatives (2-6), the second constraint fixes $\\mathbf P_4$ and the third fixes $\\mathbf P_5$:',
  's22.err1.title': 'The third constraint has β₁², not β₂²',
  's22.err1.why':
    'The thesis states the constraint correctly, but when it substitutes (2-6) into it, and in the result (2-8), the factor of $\\mathbf S_0\'\'(1)$ becomes $\\beta_2^2$. With $\\beta_2^2$ the curvature jumps at the joint unless $\\beta_1^2=\\beta_2^2$: the curvature term of a reparametrised curve scales with the square of the speed ratio, which is $\\beta_1$.',
  's22.geom.title': 'A geometric reading',
  's22.geom.p':
    'To make the construction usable for many segments, the thesis extends $\\mathbf P_1\\mathbf P_2$ and $\\mathbf P_5\\mathbf P_4$ until they meet at a point $\\mathbf E$, which becomes a vertex of the control polygon. The inner Bézier points then divide the polygon’s edges in fixed ratios, with',
  's22.err2.title': 'Use γ̃ in the form that does not divide by 1 + μ',
  's22.err2.why':
    'The thesis rearranges $\\tilde\\gamma$ into a form with $1+\\mu_1$ in a denominator. Both forms agree where both are defined, but $\\mu_1=-1$ is inside the parameter range, and there the rearranged form is $0\\cdot\\infty$. The unsimplified form works for every μ.',
  's22.algo.title': 'The algorithm (2.2.2)',
  's22.algo.p':
    'With the polygon’s vertices written $\\mathbf E_j$, parameters $\\beta_{1,j},\\beta_{2,j}$ at each joint, and — again — μ of the incoming and λ of the outgoing segment at each joint:',
  's22.algo.ends':
    'A closed polygon takes every index modulo its number of vertices. For an open (clamped) polygon $\\mathbf d_0..\\mathbf d_{n+2}$, segment $j$ uses the edge $\\mathbf d_{j+1}\\mathbf d_{j+2}$, the share $g$ left of the first edge and right of the last is 0, and $\\mathbf P_0=\\mathbf d_0$, $\\mathbf P_{3n}=\\mathbf d_{n+2}$. Parameters that make a denominator vanish (for example $\\beta_1=1$, $\\lambda=\\mu=0$ and $\\beta_2=-4$) have no spline, and the app says so.',
  's22.err3.title': 'Slips in the derivation and in the algorithm',
  's22.err3.why':
    'In the decomposition that leads to $\\tilde\\gamma$, the third vector is $\\mathbf P_2-\\mathbf P_1$ (printed $\\mathbf P_7-\\mathbf P_1$; its coefficients $c=-1$, $d=0$ are right). The algorithm of 2.2.2 renames $\\mathbf d_i$ as $\\mathbf E_i$ without saying so, its index ranges disagree with each other, it uses one pair $\\lambda_2,\\mu_1$ for all joints, and it gives no end conditions; the formulas above complete it.',
  's22.reduction':
    'With $\\beta_1=1$, $\\beta_2=0$ and $\\lambda=\\mu=0$ we get $g=k=1$: the edges are divided in thirds, the joints are the midpoints, and the curve is the uniform cubic B-spline. In general the spline is $G^2$ but not $C^2$ — the parametric derivative jumps by the factor $\\beta_1$ at a joint: geometric, not parametric, continuity.',
  's22.fig.caption':
    'A closed Beta-spline on a hexagon alternating in height, with β₁ ≠ 1, β₂ ≠ 0 and μ = −1 together (set A), against the uniform cubic B-spline of the same polygon (set B, all defaults). The curvature comb (orange) and the curvature plot stay continuous through every joint. The sliders edit the selected segment and joint.',
  's22.fig.closed': 'Closed hexagon',
  's22.fig.open': 'Open polygon',

  // 3.1
  's31.title': 'The spherical Bézier curve with shape parameters',
  's31.intro':
    'Chapter 3 moves from $\\mathbb R^3$ to the unit sphere $S^3$ of quaternions, where a curve describes a smoothly changing orientation (keyframe animation, robot motion). The route: write the curve of a basis with shape parameters as repeated linear interpolation, then replace every linear interpolation by spherical linear interpolation.',
  's31.gb.title': '3.1.1 The generalized Bernstein basis',
  's31.gb.p':
    'Reference [13] gives a basis of degree $n$ with $n$ parameters $\\lambda_1..\\lambda_n$. With $C_n^i$ the binomial coefficients and $m=\\lceil n/2\\rceil$ (the thesis writes $[n/2]$ and defines it as the smallest integer not less than $n/2$):',
  's31.gb.err1.title': 'The middle line of (3-1)',
  's31.gb.err1.why':
    'The printed middle function repeats $\\lambda_{\\lceil n/2\\rceil}$ three times (a typesetting slip), and with it the functions cannot sum to 1. The correct middle function has $+\\lambda_{m+1}t$, as the thesis’s own case $n=3$ (3-5) shows: there $B_2^3$ contains $+\\lambda_3t$.',
  's31.gb.range': 'All parameters zero give the Bernstein basis. The functions are non-negative exactly on the box (the thesis’s ranges are sharp):',
  's31.gb.n3': 'For $n=3$, the case used on the sphere:',
  's31.gb.elevation':
    'The key identity: the curve $\\sum\\mathbf P_iB_i^n$ is an ordinary Bézier curve of degree $n+1$ whose control points lie on the legs of the polygon:',
  's31.gb.err2.title': 'The quartic expansion swaps t and 1 − t at the ends',
  's31.gb.err2.why':
    'In the thesis’s expansion $\\mathbf Q_0$ multiplies $t^4$ and $\\mathbf Q_4$ multiplies $(1-t)^4$; then $\\mathbf P(0)$ would be $\\mathbf Q_4=\\mathbf P_3$. The inner terms, and the points $\\mathbf Q_1,\\mathbf Q_2,\\mathbf Q_3$, are printed correctly.',
  's31.gb.symmetry':
    'When every weight $w_k$ lies in $[0,1]$ — exactly on the range box — the curve is the Bézier curve of points on the polygon’s legs, which explains both the convex hull property and the shape control: $\\lambda_k$ slides $\\mathbf Q_k$ along the leg $\\mathbf P_{k-1}\\mathbf P_k$. For odd $n$, reversing the polygon negates the middle parameter: $B_i(t;\\lambda_1,\\lambda_2,\\lambda_3)=B_{3-i}(1-t;\\lambda_3,-\\lambda_2,\\lambda_1)$.',
  's31.gb.fig.caption':
    'The generalized Bernstein curve in $\\mathbb R^3$. Change the degree $n$ (the polygon is resampled) and the parameters; the plot shows every $B_i$ and their sum. The first choice is $n=3$ with $\\lambda_2=-3,0,3$; the second is $n=5$ with $\\lambda=(1,-4,6,-2,1)$ against the Bernstein curve.',
  's31.gb.fig.n3': 'n = 3: λ₂ = −3, 0, 3',
  's31.gb.fig.n5': 'n = 5',
  's31.sb.title': '3.1.2 Algorithm 1: the curve on S³',
  's31.sb.quat':
    'Quaternions are written $q=(w,x,y,z)=w+x\\mathbf i+y\\mathbf j+z\\mathbf k$, multiplied by Hamilton’s rule ($\\mathbf i\\mathbf j=\\mathbf k$, $\\mathbf j\\mathbf k=\\mathbf i$, $\\mathbf k\\mathbf i=\\mathbf j$); the unit quaternions form $S^3$. A unit quaternion is $q=(\\cos\\theta,\\mathbf n\\sin\\theta)=\\exp(\\mathbf n\\theta)$, with $\\ln q=(0,\\mathbf n\\theta)$ and $q^u=\\exp(u\\ln q)$. Here the points of $S^3$ are points, not rotations: $q$ and $-q$ are different, and no hemisphere flip is made.',
  's31.sb.slerp': 'The shortest path between two points of $S^3$ is a great arc, traced by spherical linear interpolation (θ is the angle between $\\mathbf Q_1$ and $\\mathbf Q_2$):',
  's31.sb.err1.title': 'Two slips in the slerp formulas',
  's31.sb.err1.why':
    'In (3-3) the second coefficient is $\\sin(t\\theta)/\\sin\\theta$; the printed $\\sin\\theta/\\sin\\theta$ would not depend on $t$. In (3-4) the second form is $(\\mathbf Q_1\\mathbf Q_2^{-1})^{1-t}\\mathbf Q_2$: with $R=\\mathbf Q_1\\mathbf Q_2^{-1}$ we have $\\mathbf Q_1=R\\mathbf Q_2$ and $\\mathbf Q_1(\\mathbf Q_1^{-1}\\mathbf Q_2)^t=R\\mathbf Q_2(\\mathbf Q_2^{-1}R^{-1}\\mathbf Q_2)^t=R^{1-t}\\mathbf Q_2$.',
  's31.sb.algo':
    'Since $\\sum\\mathbf P_iB_i^n$ is the Bézier curve of the elevated points $\\mathbf Q_k$, it can be evaluated by de Casteljau’s algorithm on them. Algorithm 1 does exactly that on the sphere: the elevated points become slerps along the legs, and every de Casteljau step becomes a slerp.',
  's31.sb.err2.title': 'Step 1 forgets the last elevated point',
  's31.sb.err2.why':
    'The de Casteljau algorithm of degree $n+1$ needs $n+2$ points. The thesis’s step 1 computes $\\mathbf Q^0_0..\\mathbf Q^0_3$ only; the last one, $\\mathbf Q^0_4=\\mathbf P_3$ (in general $\\mathbf Q^0_{n+1}=\\mathbf P_n$), is missing, and without it the curve would not end at $\\mathbf P_3$. The weight $(1-\\lambda_3)/4$ of $\\mathbf Q^0_3$ is printed correctly.',
  's31.sb.err3.title': 'The nested closed forms',
  's31.sb.err3.why':
    '$\\mathbf Q_{1,0}(t)=\\operatorname{Slerp}(\\mathbf P_0,\\mathbf Q^0_1,t)$ must depend on $t$: its exponent is $(3+\\lambda_1)t/4$. In $\\mathbf Q_{1,2}$, the factor $(\\mathbf Q^0_2)^{-1}\\mathbf Q^0_3$ contains $(\\mathbf P_1^{-1}\\mathbf P_2)^{1-(3+\\lambda_2)/6}=(\\mathbf P_1^{-1}\\mathbf P_2)^{(3-\\lambda_2)/6}$, not $(3-2\\lambda_2)/6$.',
  's31.sb.props':
    'Every slerp of unit quaternions is a unit quaternion, so the curve lies on $S^3$; it interpolates $\\mathbf P_0$ and $\\mathbf P_n$, and it stays in the linear span of its control points. From the derivative of the first and last slerp (Kim et al.’s formula, (3-7)) the end tangents are, for $n\\ge2$,',
  's31.sb.n1':
    'For $n=1$ the tangent at $t=1$ is $(1-\\lambda_1)\\,\\mathbf P_1\\ln(\\mathbf P_0^{-1}\\mathbf P_1)$, not $(n+\\lambda_n)$: with a single parameter the degree-one basis is $B_0=(1-t)(1-\\lambda_1t)$, $B_1=t(1+\\lambda_1-\\lambda_1t)$, and $B_1\'(1)=1-\\lambda_1$. The general formula holds for $n\\ge2$ (the thesis treats $n=3$ only).',
  's31.sb.shoemake':
    'All $\\lambda_i=0$ does **not** give Shoemake’s spherical Bézier curve of $\\mathbf P_0..\\mathbf P_n$; it gives Shoemake’s construction on the degree-elevated points, a curve of one degree more. In $\\mathbb R^3$ the two are the same curve; on the sphere, degree elevation does not commute with slerp, and they differ unless all control points lie on one great circle.',
  's31.sb.examples':
    'The thesis’s Examples 1 and 2 take four control points whose fourth component is 0, so that the curve stays in that 2-sphere and can be drawn by dropping the fourth component (the “w = 0” view); each example is drawn for four parameter sets A–D. Sets B and D of Example 1 and D of Example 2 lie outside the range box: their weights $w_k$ leave $[0,1]$, and the slerps extrapolate beyond the legs. The figure draws them and warns.',
  's31.sb.err4.title': 'Text and captions give different parameter sets',
  's31.sb.err4.why':
    'Example 1’s set B is $(-1,2,1.6)$ in the text but $(-1.2,-1,6)$ under Figure 1(a); Example 2’s set B is $(1,-2,1)$ in the text but $(1,-2,-1)$ under Figure 1(b). Which one was plotted cannot be told, so the figure offers both, labelled.',

  's31.fig.caption':
    'Algorithm 1 on the thesis’s Examples 1 and 2, in the w = 0 view (dropping the fourth component is exact for these curves). Sets A–D are overlaid as in Figure 1; the buttons choose which reading of set B is shown. Switch on the net to see the elevated points $\\mathbf Q^0_k$ slide along the legs as you move a slider; try the stereographic projection too.',
  's31.fig.ex1text': 'Example 1, B as in the text',
  's31.fig.ex1caption': 'Example 1, B as in the caption',
  's31.fig.ex2text': 'Example 2, B as in the text',
  's31.fig.ex2caption': 'Example 2, B as in the caption',

  // 3.2
  's32.title': 'Spline interpolation on S³',
  's32.intro':
    'To interpolate data points $\\mathbf q_0..\\mathbf q_m$ on the sphere, cubic curves of Algorithm 1 are joined end to end, each with its own three parameters. The joints have to be at least $G^1$.',
  's32.thm.title': 'Theorem 1: G¹ joining',
  's32.thm.p':
    'Let $\\mathbf P$ (control points $\\mathbf P_0..\\mathbf P_3$, last parameter $\\lambda_3^P$) be followed by $\\mathbf Q$ (control points $\\mathbf Q_0..\\mathbf Q_3$, first parameter $\\lambda_1^Q$). With the end tangents (3-8) and (3-9), $\\mathbf Q_0=\\mathbf P_3$ and $\\mathbf Q\'(0)=\\mu\\,\\mathbf P\'(1)$ with $\\mu>0$ hold exactly when',
  's32.thm.meaning': 'Geometrically, $\\mathbf P_2$, $\\mathbf P_3=\\mathbf Q_0$ and $\\mathbf Q_1$ lie on one great circle, and the joint divides the arc $\\mathbf P_2\\mathbf Q_1$ in the ratio',
  's32.thm.note':
    'The theorem is right as printed. It needs the arc $\\mathbf P_2\\mathbf Q_1$ to be shorter than π and $\\lambda_3^P,\\lambda_1^Q>-3$ (so that neither end tangent vanishes). Note that $\\lambda_3$ belongs to the first curve and $\\lambda_1$ to the second.',
  's32.spline.title': 'Constructing the spline',
  's32.spline.p':
    'The thesis builds the inner Bézier points with the great-circle operations of Catmull–Rom-type quaternion splines (its reference [39]): Double reflects $\\mathbf p$ through $\\mathbf q$ along the great circle, Bisect takes the midpoint of an arc. For every data point:',
  's32.spline.roles':
    'So $\\mathbf v_i$ lies after $\\mathbf q_i$ (towards $\\mathbf q_{i+1}$) and $\\boldsymbol\\omega_i$ before it; swapping their roles would make most segments start backwards. The repeated end points $\\mathbf q_{-1}=\\mathbf q_0$, $\\mathbf q_{m+1}=\\mathbf q_m$ are the thesis’s suggestion; then $\\mathbf v_0$ is the midpoint of the first arc and $\\boldsymbol\\omega_m$ that of the last.',
  's32.spline.g1':
    'Since $\\mathbf q_i$ is the midpoint of the arc $\\boldsymbol\\omega_i\\mathbf v_i$, the three points lie on one great circle, and Theorem 1 holds at every joint for any parameters, with the tangent length ratio',
  's32.mu.note':
    'The thesis presents $\\mu=(\\lambda_1+3)/(\\lambda_3+3)$ as a choice made “to keep the algorithm simple”. With the midpoint construction it is not a choice but a consequence: the joint halves the arc, and Theorem 1 then gives exactly this μ, with $\\lambda_1$ of the outgoing and $\\lambda_3$ of the incoming segment. Every choice of per-segment parameters is $G^1$; $C^1$ would also need $\\lambda_1^{(i)}=\\lambda_3^{(i-1)}$ and matching knot spans.',
  's32.spline.knots': 'The knots come from the cumulative chord length; they only reparametrise the curve. The local parameter of segment $i$ is',
  's32.spline.scale':
    'The app adds one parameter the thesis does not have, a tangent scale $s$ applied to the inner points ($s=1$ is the thesis’s construction; $s=1/3$ gives Catmull–Rom-sized tangents, about a third as long):',
  's32.spline.shoemake':
    'The thesis remarks that with all parameters zero, the spline of its reference [31] (Shoemake) is a special case. As explained in §3.1.2, this holds for the degree-elevated construction, not for Shoemake’s cubic on the same four points.',
  's32.example':
    'The thesis’s Example 3 interpolates six points (again with fourth component 0) and shows three curves A, B, C “with different parameters”, without printing the values. The sets in the figure are ours, chosen inside the range box to show the effect; every curve passes through all six points.',

  's32.fig.caption':
    'The G¹ spline through Example 3’s six points (sets A–C are ours), beside the orientation view: a rigid body turned by $q(t)$. Press Play or move t; the sliders act on the selected segment (or on all), and $s$ is the tangent scale. The plot shows the angular speed $|\\omega(t)|$, which in general jumps at the joints — the spline is $G^1$, not $C^1$. The second choice interpolates six orientations.',
  's32.fig.ex3': 'Example 3',
  's32.fig.keyframes': 'Orientation keyframes',

  // 3.4
  's34.title': 'The cumulative-basis quaternion curve',
  's34.intro':
    'Section 3.4 takes the λμ-B curve to the sphere in a second way, through cumulative basis functions (after Kim, Kim and Shin). In $\\mathbb R^3$ the curve is rewritten with the differences of its control points:',
  's34.sphere':
    'On the sphere a difference $\\mathbf p_i-\\mathbf p_{i-1}$ becomes the rotation from $\\mathbf q_{i-1}$ to $\\mathbf q_i$, $\\boldsymbol\\omega_i=\\ln(\\mathbf q_{i-1}^{-1}\\mathbf q_i)$, and the sum becomes a product of exponentials:',
  's34.cumulative': 'with the cumulative functions of the λμ-B basis',
  's34.err1.title': 'The inner sum starts at the product’s index',
  's34.err1.why':
    'The printed formula reuses $i$ as the summation index inside the product, and in the $\\mathbb R^3$ derivation the factor of $\\Delta\\mathbf p_2$ is printed $\\sum_{i=1}^3b_{i,3}$ although the line before has $b_2+b_3$. The cumulative function that goes with $\\boldsymbol\\omega_i$ is $\\tilde B_i=\\sum_{j=i}^3b_j$.',
  's34.deriv.title': 'Derivatives',
  's34.deriv.p':
    'Each factor $E_i$ commutes with its own $\\boldsymbol\\omega_i$ but not with the others, so the derivative of the product is a sum of products in which the order is kept:',
  's34.err2.title': 'The printed derivatives drop the exponential factors',
  's34.err2.why':
    'The thesis’s $\\mathbf q\'(t)=\\mathbf q_0\\sum_i\\boldsymbol\\omega_i\\tilde B_i\'(t)$ is right only at $t=0$, where every $E_i=1$. For $t>0$ it leaves out the factors $E_1,E_2,E_3$ around each term; even if all $\\boldsymbol\\omega_i$ commuted, the derivative would be $\\mathbf Q(t)\\sum_i\\boldsymbol\\omega_i\\tilde B_i\'(t)$, not $\\mathbf q_0\\sum_i\\dots$. On Example 1’s data the printed formula is off by up to 6 (in the length of $d\\mathbf q/dt$). The same applies to its $\\mathbf q\'\'$ and $\\mathbf q^{(n)}$.',
  's34.ends':
    'Its end tangents are right nevertheless: at $t=0$ and at $t=1$ only one cumulative function has a non-zero derivative ($\\tilde B_1\'(0)=3+\\lambda$, $\\tilde B_3\'(1)=3+\\mu$), which gives',
  's34.span':
    'Unlike Algorithm 1, this curve does not stay in the span of its control points: for Example 1’s points (fourth component 0) it leaves that 2-sphere by up to about 0.08, so the “w = 0” view, which drops the fourth component, is only approximate for it — the stereographic projection shows it faithfully. The thesis mentions a related limitation: the control points lie on a 2-sphere while the curve lies in $S^3$.',
  's34.fig.caption':
    'The cumulative-basis curve on Example 1’s points for four pairs (λ, μ). The stereographic view shows it faithfully; the w = 0 view, which drops the fourth component, is only approximate for this curve (the dropped component reaches about 0.08). The plot shows $|\\omega(t)|=|q^{-1}q\'|$, computed with the corrected derivative.',
  's34.fig.stereo': 'Stereographic view',
  's34.fig.w0': 'w = 0 view (approximate here)',
} as const;
