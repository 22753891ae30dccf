"""Data of `fourth-gimbal`: α, θ, β, γ, the four rings, E4 beside its collapsed form, and the
rank of the four rings' Jacobian."""

NAME = "fourth-gimbal"
SAY_KEYS = ("agree-exact", "agree-shown", "agree-no", "dof4-full", "dof4-near", "dof4-locked",
        "pairs-none", "pairs-xz", "pairs-yx", "pairs-both")
STRINGS = {
    "zh": {
        "title": "第四个平衡环",
        "sentence-gap": "",
        "angle-label": "{n}：{axis}",
        "axis-alpha": "绕 {axis} 轴（第一个环，最外层）",
        "axis-theta": "绕 {axis} 轴（第二个环）",
        "axis-beta": "绕 {axis} 轴（第三个环）",
        "axis-gamma": "绕 {axis} 轴（第四个环，最内层）",
        "used": "实际使用的 θ 与 β：{theta}、{beta}（离 ±90° 不到 1.5° 的角按恰好 ±90° 计算）。",
        "collapsed": "三个因子：",
        "maxdiff": "两个矩阵对应元素之差的最大绝对值：{value}。",
        "agree-exact": "两者相等，差别只在浮点舍入的量级。",
        "agree-shown": "两者在显示的四位小数内一致，但并不精确相等。",
        "agree-no": "两者不相等：θ 不是 ±90° 时，E₄ 不能写成这三个因子的乘积。",
        "rings-title": "四个嵌套的平衡环：由外到内分别绕 x、y′、z″、x‴ 转动。每个环画成垂直于自身转轴的圆，"
                       "小圆点标出下一根轴固定在这个环上的位置；转轴重合的环用粗线画出。",
        "pairs-none": "没有两个环的转轴重合。",
        "pairs-xz": "x 与 z″ 重合，前三个环锁死了；但第四个环 x‴ 补回了丢失的方向。",
        "pairs-yx": "y′ 与 x‴ 重合，但 x、y′、z″ 仍然指向三个不同的方向。",
        "pairs-both": "x 与 z″ 重合，y′ 与 x‴ 也重合：四根转轴只剩两个方向。",
        "dof-head": "自由度计",
        "dof-intro": "现在雅可比矩阵 J 有四列：{wa} = x，{wt} = y′，{wb} = z″，{wg} = x‴，"
                     "其中 x‴ = {E3} x 是第四个环的转轴（世界坐标）。",
        "sv": "J 的奇异值",
        "sv-meter": "奇异值 σ{k}",
        "rank-line": "四个环的 J（3 × 4）的秩：{rank}；只用前三个环时的秩：{rank3}。",
        "dof4-full": "秩为 3：四个环能让物体朝全部三个方向转动。",
        "dof4-near": "秩为 3，但很勉强：最小的奇异值小于 0.1，有一个方向几乎丢失。",
        "dof4-locked": "秩为 2：四个环只张成两个方向，又锁死了。",
    },
    "en": {
        "title": "A fourth gimbal",
        "sentence-gap": " ",
        "angle-label": "{n}: {axis}",
        "axis-alpha": "about {axis} (first ring, outermost)",
        "axis-theta": "about {axis} (second ring)",
        "axis-beta": "about {axis} (third ring)",
        "axis-gamma": "about {axis} (fourth ring, innermost)",
        "used": "Angles used: θ = {theta}, β = {beta} (an angle within 1.5° of ±90° is used as exactly ±90°).",
        "collapsed": "Three factors: ",
        "maxdiff": "Largest difference between corresponding entries: {value}.",
        "agree-exact": "The two are equal, up to floating-point rounding.",
        "agree-shown": "They agree to the four decimals shown, but not exactly.",
        "agree-no": "They differ: with θ away from ±90°, E₄ is not the product of these three factors.",
        "rings-title": "Four nested gimbal rings, turning from the outside in about x, y′, z″ and x‴. Each ring is "
                       "drawn as a circle at right angles to its own axis; a dot marks where the next axle is fixed "
                       "to it. Rings that share an axis are drawn thick.",
        "pairs-none": "No two ring axes line up.",
        "pairs-xz": "x and z″ line up, so the first three rings are locked; but the fourth ring, x‴, supplies the "
                    "lost direction.",
        "pairs-yx": "y′ and x‴ line up, but x, y′ and z″ still point in three different directions.",
        "pairs-both": "x lines up with z″ and y′ with x‴: the four axes point in only two directions.",
        "dof-head": "Degree-of-freedom meter",
        "dof-intro": "The Jacobian J now has four columns: {wa} = x, {wt} = y′, {wb} = z″ and {wg} = x‴, where "
                     "x‴ = {E3} x is the fourth ring's axis in world coordinates.",
        "sv": "Singular values of J",
        "sv-meter": "singular value σ{k}",
        "rank-line": "Rank of the four rings' J (3 × 4): {rank}; with the first three rings only: {rank3}.",
        "dof4-full": "Rank 3: the four rings can turn the body in all three directions.",
        "dof4-near": "Rank 3, but only just: the smallest singular value is below 0.1, so one direction is almost "
                     "lost.",
        "dof4-locked": "Rank 2: the four rings span only two directions; the chain is locked again.",
    },
}
