"""Data of `conjugation`: α about x and β about y′; the rotation about y′ by Rodrigues and
by conjugation, then R_y′(β)Rx(α) = Rx(α)Ry(β), with the pose and the axis y′ drawn."""
NAME = "conjugation"

STRINGS = {
    "zh": {
        "title": "绕转动后的轴 y′ 旋转：罗德里格斯公式与共轭",
        "angle-label": "{n}：绕 {axis} 轴转过的角",
        "axis": "转轴 y′ = Rx(α) {e_y} =",
        "rodrigues": "罗德里格斯公式，绕单位向量 y′",
        "conjugate": "共轭：先撤销、再绕世界 y 轴转、再恢复",
        "inverse-note": "这里的 Rx(α)⁻¹ 取的是转置 Rx(α)ᵀ：旋转矩阵是正交矩阵，它的逆就是它的转置。",
        "maxdiff": "两种算法之差的最大绝对值（只剩舍入误差）：",
        "products": "代入乘积，逆矩阵消去：",
        "maxdiff-product": "两个乘积之差的最大绝对值：",
        "figure-title": "两次旋转后的物体坐标轴（红 x、绿 y、蓝 z）、灰色的世界坐标轴，以及高亮的轴 y′：物体的 y 轴始终落在它上面",
    },
    "en": {
        "title": "A turn about the moved axis y′: Rodrigues' formula against the conjugate",
        "angle-label": "{n}: angle about {axis}",
        "axis": "The axis y′ = Rx(α) {e_y} =",
        "rodrigues": "Rodrigues' formula about the unit vector y′",
        "conjugate": "Conjugation: undo, turn about world y, redo",
        "inverse-note": "Here Rx(α)⁻¹ is computed as the transpose Rx(α)ᵀ: a rotation matrix is orthogonal, so its inverse is its transpose.",
        "maxdiff": "Largest |difference| between the two (rounding error only):",
        "products": "Substituted into the product, the inverse cancels:",
        "maxdiff-product": "Largest |difference| between the two products:",
        "figure-title": "The body axes after both rotations (x red, y green, z blue), the grey world axes and the highlighted axis y′, on which the body's y axis stays",
    },
}

