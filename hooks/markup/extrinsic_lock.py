"""Data of `extrinsic-lock`: three turns about world z, y and x, E beside its collapsed form,
and the body with the two turns that coincide at the lock."""

NAME = "extrinsic-lock"
SAY_KEYS = ("snap-on", "snap-off", "agree-exact", "agree-shown", "agree-no", "story-locked", "story-free")
STRINGS = {
    "zh": {
        "title": "只用世界坐标轴的万向锁：外旋 z–y–x",
        "sentence-gap": "",
        "angle-label": "a{n}：第 {n} 步，绕世界 {axis}",
        "axis-a1": "{axis} 轴（即正文里的 β）",
        "axis-a2": "{axis} 轴",
        "axis-a3": "{axis} 轴（即正文里的 α）",
        "used": "实际使用的 a2：{value}。",
        "snap-on": "它离 ±90° 不到 1.5°，所以按恰好 ±90° 计算。",
        "snap-off": "按设定值计算；离 ±90° 不到 1.5° 时，会吸附到恰好 ±90°。",
        "combined": "合在一起的角 a3 {sign} a1 = {value}。",
        "zx-angle": "物体 z 轴与世界 x 轴所在直线的夹角：{value}。",
        "story-locked": "物体的 z 轴落在世界 x 轴上：最后一步绕世界 x 轴的转动，是让物体绕它自己的 z 轴打转，"
                        "也就是把第一步又做了一遍。两个小圆共轴，加粗显示；起作用的只有合在一起的角。",
        "story-free": "物体的 z 轴不在世界 x 轴上：最后一步绕世界 x 轴的转动会把它移开，这是第一步做不到的。",
        "collapsed": "两个因子：",
        "maxdiff": "两个矩阵对应元素之差的最大绝对值：{value}。",
        "agree-exact": "两者相等，差别只在浮点舍入的量级。",
        "agree-shown": "两者在显示的四位小数内一致，但并不精确相等。",
        "agree-no": "两者不相等：a2 不是 ±90° 时，E 不能写成这两个因子的乘积。",
        "figure-title": "旋转后的物体（红 x、绿 y、蓝 z）与灰色的世界坐标轴。两个小圆分别代表第 3 步绕世界 x 轴的转动"
                        "和第 1 步绕物体 z 轴的转动；两者共轴时加粗显示。",
    },
    "en": {
        "title": "Gimbal lock with world axes only: extrinsic z–y–x",
        "sentence-gap": " ",
        "angle-label": "a{n}: step {n}, about world {axis}",
        "axis-a1": "{axis} (the article's β)",
        "axis-a2": "{axis}",
        "axis-a3": "{axis} (the article's α)",
        "used": "a2 used: {value}.",
        "snap-on": "It lies within 1.5° of ±90°, so the widget uses exactly ±90°.",
        "snap-off": "Used as set; within 1.5° of ±90° it would snap to exactly ±90°.",
        "combined": "Combined angle a3 {sign} a1 = {value}.",
        "zx-angle": "Angle between the body z axis and the line of the world x axis: {value}.",
        "story-locked": "The body's z axis lies on world x: the last turn, about world x, spins the body about its own "
                        "z axis, which is what the first turn did. The two small circles share an axis and are drawn "
                        "thick; only the combined angle matters.",
        "story-free": "The body's z axis is off world x: the last turn, about world x, moves it, which the first turn "
                      "could not do.",
        "collapsed": "Two factors: ",
        "maxdiff": "Largest difference between corresponding entries: {value}.",
        "agree-exact": "The two are equal, up to floating-point rounding.",
        "agree-shown": "They agree to the four decimals shown, but not exactly.",
        "agree-no": "They differ: with a2 away from ±90°, E is not the product of these two factors.",
        "figure-title": "The rotated body (x red, y green, z blue) and the grey world axes. The two small circles stand "
                        "for step 3, the turn about world x, and step 1, the turn about the body's z axis; when they "
                        "share an axis they are drawn thick.",
    },
}
