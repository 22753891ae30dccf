"""What hooks/markup builds once, at import: the widget modules it finds and figure-stepper's step
sentences. The builders are called here again, so that a change in them cannot hide behind a table
that was made before the test ran."""
from hooks import markup
from hooks.markup import figure_stepper
from tests.conftest import ROOT


def test_every_widget_template_has_its_markup_module_found_by_name():
    found = markup._load()
    templates = {p.stem for p in (ROOT / "hooks" / "markup" / "templates").glob("*.html") if not p.stem.startswith("picture-")}
    assert set(found) == templates == {"commutativity", "composition-stepper", "conjugation", "conventions", "euler-recovery",
                                       "extrinsic-lock", "figure-stepper", "fourth-gimbal", "frame-explorer",
                                       "gimbal-lock-lab", "interpolation", "lock-flight"}
    # A widget's still picture (md:picture) is a template beside its own.
    assert {p.stem for p in (ROOT / "hooks" / "markup" / "templates").glob("picture-*.html")} == {"picture-gimbal-lock-lab"}
    for name, module in found.items():
        assert module.NAME == name and module.__name__ == "hooks.markup." + name.replace("-", "_")


# The source note's figures, read from their captions: 40° about x then 50° about y (2: about the world's
# axes, 3: about the moved y′), the lock's 30° then π/2 (5: intrinsic, 7: extrinsic), the appendix's 45°.
STEP_SENTENCES = {
    "en": {
        "fig1-step0": "Not rotated: the body axes coincide with the world axes",
        "fig2-step1": "Step 1 of 2: about world x by 40°", "fig2-step2": "Step 2 of 2: about world y by 50°",
        "fig3-step1": "Step 1 of 2: about x by 40°", "fig3-step2": "Step 2 of 2: about y′ by 50°",
        "fig4-step1": "Step 1 of 1: about x by 30°",
        "fig5-step1": "Step 1 of 2: about x by 30°", "fig5-step2": "Step 2 of 2: about y′ by 90°",
        "fig6-step1": "Step 1 of 1: about world z by 30°",
        "fig7-step1": "Step 1 of 2: about world z by 30°", "fig7-step2": "Step 2 of 2: about world y by 90°",
        "fig8-step1": "Step 1 of 2: about x by 30°", "fig8-step2": "Step 2 of 2: about y′ by 45°",
    },
    "zh": {
        "fig1-step0": "未旋转：物体坐标轴与世界坐标轴重合",
        "fig2-step1": "步骤 1/2：绕世界 x 轴转 40°", "fig2-step2": "步骤 2/2：绕世界 y 轴转 50°",
        "fig3-step1": "步骤 1/2：绕 x 轴转 40°", "fig3-step2": "步骤 2/2：绕 y′ 轴转 50°",
        "fig4-step1": "步骤 1/1：绕 x 轴转 30°",
        "fig5-step1": "步骤 1/2：绕 x 轴转 30°", "fig5-step2": "步骤 2/2：绕 y′ 轴转 90°",
        "fig6-step1": "步骤 1/1：绕世界 z 轴转 30°",
        "fig7-step1": "步骤 1/2：绕世界 z 轴转 30°", "fig7-step2": "步骤 2/2：绕世界 y 轴转 90°",
        "fig8-step1": "步骤 1/2：绕 x 轴转 30°", "fig8-step2": "步骤 2/2：绕 y′ 轴转 45°",
    },
}
STEPS = {"2": 2, "3": 2, "4": 1, "5": 2, "6": 1, "7": 2, "8": 2}
STEP_ZERO = {"en": "Step 0 of {n}: not rotated yet; the body axes coincide with the world axes",
             "zh": "步骤 0/{n}：尚未旋转，物体坐标轴与世界坐标轴重合"}


def test_each_figures_steps_are_said_with_their_axis_and_angle():
    for lang, sentences in STEP_SENTENCES.items():
        expected = {**sentences, **{f"fig{fig}-step0": STEP_ZERO[lang].format(n=n) for fig, n in STEPS.items()}}
        assert figure_stepper.step_messages(figure_stepper.WORDS[lang]) == expected
