"""Data of `gimbal-lock-lab`: α, θ, β with nudges, the rings, E beside its collapsed form,
the degree-of-freedom meter and the trace of the body axes."""

NAME = "gimbal-lock-lab"
SAY_KEYS = ("snap-on", "snap-off", "agree-exact", "agree-shown", "agree-no", "nudge-sum", "nudge-diff",
        "nudge-free", "rings-locked", "rings-free", "dof-full", "dof-near", "dof-locked",
        "trace-locked", "trace-free")
STRINGS = {
    "zh": {
        "title": "万向锁实验室：三个环与自由度",
        "sentence-gap": "",
        "angle-label": "{n}：{axis}",
        "axis-alpha": "绕 {axis} 轴（外环）",
        "axis-theta": "绕 {axis} 轴（中环）",
        "axis-beta": "绕 {axis} 轴（内环）",
        "theta-used": "实际使用的中间角 θ：{value}。",
        "snap-on": "它离 ±90° 不到 1.5°，所以按恰好 ±90° 计算。",
        "snap-off": "按设定值计算；离 ±90° 不到 1.5° 时，会吸附到恰好 ±90°。",
        "nudge-against": "让 α 与 β 反向转动：",
        "nudge-together": "让 α 与 β 同向转动：",
        "nudge-up-down": "α +10°，β −10°",
        "nudge-down-up": "α −10°，β +10°",
        "nudge-up-up": "α +10°，β +10°",
        "nudge-down-down": "α −10°，β −10°",
        "nudge-sum": "θ = 90° 时，E 只取决于 α + β：反向转动两个角，E 保持不变；同向转动则会改变它。",
        "nudge-diff": "θ = −90° 时，E 只取决于 α − β：同向转动两个角，E 保持不变；反向转动则会改变它。",
        "nudge-free": "此时 α 和 β 绕不同的轴转动物体，上面每个按钮都会改变 E。",
        "sums": "α + β = {sum}，α − β = {diff}。",
        "collapsed": "两个因子：",
        "maxdiff": "两个矩阵对应元素之差的最大绝对值：{value}。",
        "agree-exact": "两者相等，差别只在浮点舍入的量级。",
        "agree-shown": "两者在显示的四位小数内一致，但并不精确相等。",
        "agree-no": "两者不相等：不在万向锁上时，E 不能写成这两个因子的乘积。",
        "rings-title": "三个嵌套的平衡环：外环绕世界 x 轴，中环绕 y′，内环绕 z″。每个环画成垂直于自身转轴的圆，"
                       "小圆点标出下一根轴固定在这个环上的位置；转轴重合的两个环用粗线画出。",
        "rings-locked": "外环（轴 x）与内环（轴 z″）的转轴重合，两个环落在同一平面内，图中用粗线标出。",
        "rings-free": "三个环的转轴指向三个不同的方向。",
        "dof-head": "自由度计",
        "dof-intro": "雅可比矩阵 J 的三列，是每个角以单位速率转动时物体的角速度（世界坐标）："
                     "{wa} = x，{wt} = y′，{wb} = z″。它的秩就是此刻还能独立转动的方向数。",
        "sv": "J 的奇异值",
        "sv-meter": "奇异值 σ{k}",
        "rank-line": "秩（大于 10⁻⁹ 的奇异值个数）：{rank}；|cos θ| = {cos}；det J = {det}。",
        "dof-full": "3 个独立方向：完全自由。",
        "dof-near": "接近锁死：有一个方向几乎丢失（|cos θ| < 0.1）。",
        "dof-locked": "锁死：只剩 2 个方向。",
        "trace-head": "α 与 β 扫遍一周时，物体的轴能指向哪里",
        "trace-title": "单位球面上的点：θ 保持不变、α 和 β 每隔 15° 取遍一周时，物体 z 轴（蓝）与 x 轴（红）的端点；"
                       "大圆点是当前的姿态，淡色的点在球的背面。",
        "trace-count": "{combos} 种 (α, β) 组合中，不同朝向的个数：{orientations}；物体 z 轴所指的不同方向的个数：{zpoints}。",
        "trace-locked": "z 轴被钉在世界 x 轴上：所有组合都把它送到同一个点。",
        "trace-free": "z 轴描出一个绕世界 x 轴、半径为 |cos θ| 的圆：β 从不移动它，只有 α 能。",
    },
    "en": {
        "title": "Gimbal lock lab: three rings and their degrees of freedom",
        "sentence-gap": " ",
        "angle-label": "{n}: {axis}",
        "axis-alpha": "about {axis} (outer ring)",
        "axis-theta": "about {axis} (middle ring)",
        "axis-beta": "about {axis} (inner ring)",
        "theta-used": "Middle angle θ used: {value}.",
        "snap-on": "It lies within 1.5° of ±90°, so the lab uses exactly ±90°.",
        "snap-off": "Used as set; within 1.5° of ±90° it would snap to exactly ±90°.",
        "nudge-against": "Turn α and β against each other:",
        "nudge-together": "Turn α and β together:",
        "nudge-up-down": "α +10°, β −10°",
        "nudge-down-up": "α −10°, β +10°",
        "nudge-up-up": "α +10°, β +10°",
        "nudge-down-down": "α −10°, β −10°",
        "nudge-sum": "At θ = 90°, E depends only on α + β: turning the two against each other leaves E unchanged, "
                     "turning them together changes it.",
        "nudge-diff": "At θ = −90°, E depends only on α − β: turning the two together leaves E unchanged, "
                      "turning them against each other changes it.",
        "nudge-free": "Here α and β turn the body about different axes, so each of these buttons changes E.",
        "sums": "α + β = {sum}, α − β = {diff}.",
        "collapsed": "Two factors: ",
        "maxdiff": "Largest difference between corresponding entries: {value}.",
        "agree-exact": "The two are equal, up to floating-point rounding.",
        "agree-shown": "They agree to the four decimals shown, but not exactly.",
        "agree-no": "They differ: away from the lock, E is not the product of these two factors.",
        "rings-title": "Three nested gimbal rings: the outer one turns about world x, the middle one about y′, the inner "
                       "one about z″. Each ring is drawn as a circle at right angles to its own axis; a dot marks where "
                       "the next axle is fixed to it. Two rings that share an axis are drawn thick.",
        "rings-locked": "The outer ring (axis x) and the inner ring (axis z″) share one axis and lie in one plane; "
                        "both are drawn thick.",
        "rings-free": "The three ring axes point in three different directions.",
        "dof-head": "Degree-of-freedom meter",
        "dof-intro": "The Jacobian J has as its columns the body's angular velocity, in world coordinates, when each "
                     "angle turns at unit rate: {wa} = x, {wt} = y′, {wb} = z″. Its rank is the number of independent "
                     "directions the body can still turn in.",
        "sv": "Singular values of J",
        "sv-meter": "singular value σ{k}",
        "rank-line": "Rank (singular values above 10⁻⁹): {rank}; |cos θ| = {cos}; det J = {det}.",
        "dof-full": "3 independent directions: full freedom.",
        "dof-near": "Nearly locked: one direction is almost lost (|cos θ| < 0.1).",
        "dof-locked": "Locked: only 2 directions.",
        "trace-head": "Where the body axes can point as α and β sweep the full circle",
        "trace-title": "Points on the unit sphere: the tips of the body z axis (blue) and x axis (red) with θ held and "
                       "α and β taking every 15° round the circle; the large dots are the current pose, faint dots lie "
                       "behind the sphere.",
        "trace-count": "Different orientations among the {combos} combinations of α and β: {orientations}. "
                       "Different directions of the body z axis: {zpoints}.",
        "trace-locked": "The body z axis is pinned to world x: every combination puts it on the same point.",
        "trace-free": "The body z axis traces a circle of radius |cos θ| about world x: β never moves it, only α does.",
    },
}
