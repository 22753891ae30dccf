"""Data of `composition-stepper`: two angles, a step control, extrinsic and intrinsic side by
side (figure, the axis in use, the matrix), then the identity intrinsic x-y′ = extrinsic y-x."""
NAME = "composition-stepper"
SAY_KEYS = ("step-0", "step-1", "step-2", "axis-none", "axis-x", "axis-world-y", "axis-body-y")

STRINGS = {
    "zh": {
        "title": "外旋与内旋，一步一步对照",
        "step": "步骤",
        "step-prev": "上一步",
        "step-next": "下一步",
        "step-0": "第 0 步（共 2 步）：起始姿态，还没有做任何旋转。",
        "step-1": "第 1 步（共 2 步）：第一次旋转，绕 x 轴转 a1。",
        "step-2": "第 2 步（共 2 步）：第二次旋转，转 a2。绕的是哪一根 y？",
        "axis-none": "尚未旋转：物体坐标轴与世界坐标轴重合。",
        "axis-x": "绕 x 轴转动（高亮）：这一步之前物体坐标系与世界坐标系重合，两种方式没有区别。",
        "axis-world-y": "绕世界的 y 轴转动（高亮）：第一次旋转没有移动这根轴。",
        "axis-body-y": "绕物体自己的 y′ 轴转动（高亮）：这是第一次旋转把 y 轴带到的位置。",
        "extrinsic-title": "外旋：绕固定的世界轴",
        "intrinsic-title": "内旋：绕物体自身的轴",
        "extrinsic-figure": "外旋的物体坐标轴（红 x、绿 y、蓝 z）、灰色的世界坐标轴，以及高亮的当前转轴",
        "intrinsic-figure": "内旋的物体坐标轴（红 x、绿 y、蓝 z）、灰色的世界坐标轴，以及高亮的当前转轴",
        "figures-hint": "拖动任一图形，或选中它后按方向键，即可同时转动两幅图的视角",
        "step-diff": "这一步两个矩阵之差的最大绝对值：",
        "identity-title": "同一个乘积的两种读法",
        "identity-intro": "下面按整角 a1、a2 计算。左边真的绕移动后的轴 y′ 转动（用罗德里格斯公式），右边按外旋规则先绕世界 y 轴、再绕世界 x 轴转动。",
        "int-xy": "内旋 x-y′",
        "ext-yx": "外旋 y-x，角度倒序",
        "maxdiff": "两者之差的最大绝对值（只剩舍入误差）：",
        "maxdiff-same": "对照：内旋 x-y′ 与同样顺序的外旋 x-y 之差的最大绝对值：",
    },
    "en": {
        "title": "Extrinsic against intrinsic, step by step",
        "step": "Step",
        "step-prev": "Previous step",
        "step-next": "Next step",
        "step-0": "Step 0 of 2: the starting pose, before any rotation.",
        "step-1": "Step 1 of 2: the first rotation, about x by a1.",
        "step-2": "Step 2 of 2: the second rotation, by a2. But about which y?",
        "axis-none": "No rotation yet: the body axes coincide with the world axes.",
        "axis-x": "Turning about x (highlighted): before this step the body and world frames coincide, so both ways agree.",
        "axis-world-y": "Turning about the world y axis (highlighted), which the first rotation did not move.",
        "axis-body-y": "Turning about the body's own y′ axis (highlighted): where the first rotation carried y.",
        "extrinsic-title": "Extrinsic: about the fixed world axes",
        "intrinsic-title": "Intrinsic: about the body's own axes",
        "extrinsic-figure": "Extrinsic: the body axes (x red, y green, z blue), the grey world axes and the highlighted axis in use",
        "intrinsic-figure": "Intrinsic: the body axes (x red, y green, z blue), the grey world axes and the highlighted axis in use",
        "figures-hint": "Drag either figure, or focus it and press the arrow keys, to turn both views",
        "step-diff": "Largest |difference| between the two matrices at this step:",
        "identity-title": "One product, read two ways",
        "identity-intro": "At the full angles a1 and a2. On the left the second turn really is about the moved axis y′ (by Rodrigues' formula); on the right it follows the extrinsic rule: about world y first, then about world x.",
        "int-xy": "Intrinsic x-y′",
        "ext-yx": "Extrinsic y-x, angles reversed",
        "maxdiff": "Largest |difference| (rounding error only):",
        "maxdiff-same": "For contrast, intrinsic x-y′ against extrinsic x-y in the same order, largest |difference|:",
    },
}


