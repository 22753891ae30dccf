"""Data of `commutativity`: θ about x and φ about z, both products, their difference, the
largest entry of it, a verdict, and the box posed by each product."""
NAME = "commutativity"
SAY_KEYS = ("commute", "differ")

STRINGS = {
    "zh": {
        "title": "顺序要紧：Rx(θ) Rz(φ) 与 Rz(φ) Rx(θ)",
        "angle-label": "{n}：绕 {axis} 轴转过的角",
        "diff": "两者之差",
        "maxdiff": "差矩阵中绝对值最大的元素：",
        "commute": "两个乘积完全相同：在这组角度下，两次旋转可以交换顺序。",
        "differ": "两个乘积不同：交换两次旋转的顺序，得到的是另一个姿态。",
        "xz-figure": "按 Rx(θ)Rz(φ) 摆放的物体：物体坐标轴（红 x、绿 y、蓝 z）与灰色的世界坐标轴",
        "zx-figure": "按 Rz(φ)Rx(θ) 摆放的物体：物体坐标轴（红 x、绿 y、蓝 z）与灰色的世界坐标轴",
        "figures-hint": "拖动任一图形，或选中它后按方向键，即可同时转动两幅图的视角",
    },
    "en": {
        "title": "Order matters: Rx(θ) Rz(φ) against Rz(φ) Rx(θ)",
        "angle-label": "{n}: angle about {axis}",
        "diff": "Their difference",
        "maxdiff": "Largest absolute entry of the difference:",
        "commute": "The two products are identical: at these angles the two rotations commute.",
        "differ": "The two products differ: swapping the two rotations gives another pose.",
        "xz-figure": "The box posed by Rx(θ)Rz(φ): body axes (x red, y green, z blue) and the grey world axes",
        "zx-figure": "The box posed by Rz(φ)Rx(θ): body axes (x red, y green, z blue) and the grey world axes",
        "figures-hint": "Drag either figure, or focus it and press the arrow keys, to turn both views",
    },
}
