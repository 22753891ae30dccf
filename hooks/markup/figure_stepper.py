"""Data of `figure-stepper`: one of the source note's figures, a step slider with previous/next
buttons, what the current step does, and a captioned 3D view."""
from widgets.figure_stepper import FIGURES, STAGED, step_names
from widgets.formatting import fmt_angle

NAME = "figure-stepper"

CAPTIONS = {
    "zh": {
        "1": "一个物体，以及固定在它身上、两两正交的三根坐标轴 x、y、z。它还没有旋转，所以这三根轴与灰色的世界坐标轴重合。",
        "2": "外旋：先绕世界 x 轴转 40°，再绕世界 y 轴转 50°。第一步之后，物体自己的 y 轴已经偏离了世界 y 轴，第二步绕的仍是高亮的世界 y 轴。",
        "3": "内旋：先绕 x 轴转 40°，再绕转动后的物体轴 y′ 转 50°。第二步绕的是高亮的 y′，它与世界 y 轴不是同一根轴。",
        "4": "万向锁的例子，第 1 步：绕 x 轴转 30°。物体的 x 轴仍在世界 x 轴上，y 轴和 z 轴在世界 yz 平面内倾斜。",
        "5": "第 2 步：在绕 x 轴转过 30° 之后，再绕 y′ 转 π/2。物体的 z 轴（z″）被转到原来的 x 轴上，图中用红色标出了这根轴。",
        "6": "用外旋讲万向锁，第 1 步：绕世界 z 轴转 30°。此时两个坐标系还重合，这也是绕物体自己的 z 轴转动。",
        "7": "第 2 步：在绕世界 z 轴转过 30° 之后，再绕世界 y 轴转 π/2。物体的 z 轴落在世界 x 轴上（红色标出），此后再绕世界 x 轴转动，转动的就是物体的 z 轴。",
        "4-at0": "万向锁的例子，第 1 步之前：物体坐标轴仍与世界坐标轴重合。第 1 步将绕 x 轴转 30°。",
        "5-at0": "万向锁的例子，尚未开始：物体坐标轴与世界坐标轴重合。第 1 步将绕 x 轴转 30°，第 2 步再绕 y′ 转 π/2。",
        "5-at1": "万向锁的例子，第 1 步：绕 x 轴转 30°。第 2 步再绕 y′ 转 π/2，会把物体的 z 轴转到原来的 x 轴上。",
        "6-at0": "用外旋讲万向锁，第 1 步之前：两个坐标系重合。第 1 步将绕世界 z 轴转 30°。",
        "7-at0": "用外旋讲万向锁，尚未开始：两个坐标系重合。第 1 步将绕世界 z 轴转 30°，第 2 步再绕世界 y 轴转 π/2。",
        "7-at1": "第 1 步：绕世界 z 轴转 30°，这也是绕物体自己的 z 轴转动。第 2 步再绕世界 y 轴转 π/2，会让物体的 z 轴落到世界 x 轴上。",
        "8": "附录中的两次内旋：先绕 x 轴转 30°，再绕转动后的轴 y′ 转 45°。",
    },
    "en": {
        "1": "An object with three mutually perpendicular axes x, y and z attached to it. It has not been rotated, so these axes coincide with the grey world axes.",
        "2": "Extrinsic: 40° about the world x axis, then 50° about the world y axis. After the first step the body's own y axis has moved away from the world y axis, yet the second step still turns about the highlighted world y axis.",
        "3": "Intrinsic: 40° about x, then 50° about the moved body axis y′. The second step turns about the highlighted y′, which is not the world y axis.",
        "4": "The lock example, step 1: 30° about x. The body's x axis stays on the world x axis; its y and z axes tilt within the world yz-plane.",
        "5": "Step 2: after 30° about x, a turn of π/2 about y′. The body's z axis (z″) is carried onto the original x axis, marked in red.",
        "6": "The lock told extrinsically, step 1: 30° about the world z axis. The two frames still coincide, so this is also a turn about the body's own z axis.",
        "7": "Step 2: after 30° about the world z axis, a turn of π/2 about the world y axis. The body's z axis now lies on the world x axis (marked in red), so any further turn about world x spins the body about its own z axis.",
        "4-at0": "The lock example, before step 1: the body axes still coincide with the world axes. Step 1 will turn 30° about x.",
        "5-at0": "The lock example, not started: the body axes coincide with the world axes. Step 1 will turn 30° about x, and step 2 a further π/2 about y′.",
        "5-at1": "The lock example, step 1: 30° about x. Step 2, a turn of π/2 about y′, will carry the body's z axis onto the original x axis.",
        "6-at0": "The lock told extrinsically, before step 1: the two frames coincide. Step 1 will turn 30° about the world z axis.",
        "7-at0": "The lock told extrinsically, not started: the two frames coincide. Step 1 will turn 30° about the world z axis, and step 2 a further π/2 about the world y axis.",
        "7-at1": "Step 1: 30° about the world z axis, which is also a turn about the body's own z axis. Step 2, a turn of π/2 about the world y axis, will bring the body's z axis onto the world x axis.",
        "8": "The two intrinsic rotations of the appendix: 30° about x, then 45° about the moved axis y′.",
    },
}

WORDS = {
    "zh": {
        "figure-label": "图 {n}",
        "step-label": "步骤",
        "prev-step": "上一步",
        "next-step": "下一步",
        "turned": "本步已转过：",
        "stepper-title": "图 {n} 的三维视图：旋转后的物体坐标轴（红 x、绿 y、蓝 z）、灰色的世界坐标轴、"
                         "上一步结束时的物体坐标轴（淡色虚线）、本步的转轴（橙色）及表示转动方向的箭头",
        "lock-label-5": "z″ 落在原 x 轴上",
        "lock-label-7": "绕世界 x 转 = 绕物体 z 转",
        "fig5-locked": "红色标出：物体的 z 轴（z″）此刻落在原来的 x 轴上，也就是世界 x 轴上。"
                       "最后一次绕 z″ 的旋转，将与第一次旋转绕同一根世界坐标轴。",
        "fig7-locked": "红色标出：物体的 z 轴此刻落在世界 x 轴上。此后再绕世界 x 轴转动，"
                       "物体就是在绕它自己的 z 轴打转，这正是第 1 步已经做过的事。",
        "lock-none": "",
        "unrotated": "未旋转：物体坐标轴与世界坐标轴重合",
        "step-0": "步骤 0/{n}：尚未旋转，物体坐标轴与世界坐标轴重合",
        "step-intrinsic": "步骤 {k}/{n}：绕 {axis} 轴转 {angle}",
        "step-extrinsic": "步骤 {k}/{n}：绕世界 {axis} 轴转 {angle}",
    },
    "en": {
        "figure-label": "Figure {n}.",
        "step-label": "Step",
        "prev-step": "Previous step",
        "next-step": "Next step",
        "turned": "Turned so far in this step: ",
        "stepper-title": "Figure {n} in 3D: the rotated body axes (x red, y green, z blue), the grey world axes, "
                         "the body axes as they were before this step (faint, dashed), the axis of the current "
                         "step (orange) and an arrow for its sense of rotation",
        "lock-label-5": "z″ on the original x axis",
        "lock-label-7": "world x turn = body z turn",
        "fig5-locked": "Marked in red: the body's z axis (z″) now lies on the original x axis, which is the world "
                       "x axis. A final rotation about z″ would turn about the same world axis as the first one.",
        "fig7-locked": "Marked in red: the body's z axis now lies on the world x axis. A further turn about world "
                       "x spins the body about its own z axis, which is exactly what step 1 already did.",
        "lock-none": "",
        "unrotated": "Not rotated: the body axes coincide with the world axes",
        "step-0": "Step 0 of {n}: not rotated yet; the body axes coincide with the world axes",
        "step-intrinsic": "Step {k} of {n}: about {axis} by {angle}",
        "step-extrinsic": "Step {k} of {n}: about world {axis} by {angle}",
    },
}


def step_messages(w: dict) -> dict:
    """The sentence for every step of every figure, keyed as render() names them."""
    out = {}
    for fig, seq in FIGURES.items():
        n = len(seq.steps)
        out[f"fig{fig}-step0"] = w["step-0"].format(n=n) if n else w["unrotated"]
        for k, ((_, angle), name) in enumerate(zip(seq.steps, step_names(fig)), start=1):
            out[f"fig{fig}-step{k}"] = w[f"step-{seq.frame}"].format(k=k, n=n, axis=name, angle=fmt_angle(angle))
    return out


STRINGS = {lang: {**WORDS[lang], **step_messages(WORDS[lang]),
                  **{f"caption-{n}": c for n, c in CAPTIONS[lang].items()}} for lang in WORDS}


def context(params: dict, data: dict, spec: dict, t: dict) -> dict:
    """The figure, its number of steps, the step shown, and the messages its steps may say."""
    fig = params["figure"]
    seq = FIGURES[fig]
    n = len(seq.steps)
    captions = [f"caption-{fig}-at{j}" for j in range(n) if fig in STAGED] + [f"caption-{fig}"]
    step_keys = [f"fig{fig}-step{j}" for j in range(n + 1)]
    lock_keys = [f"fig{fig}-locked", "lock-none"] if seq.lock else []
    return {"fig": fig, "steps": n, "step": min(int(params["step"]), n), "lock": seq.lock,
            "say_keys": step_keys + captions + lock_keys, "step_keys": step_keys, "lock_keys": lock_keys}
