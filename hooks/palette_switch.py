"""Material's rule that stills transitions while the colour scheme switches, taken out of its CSS.

The rule is keyed on an attribute that Material's palette sets on <body> as the page loads
(data-md-color-switching), not only when the reader switches. Any rule keyed on it makes setting
it restyle every rendered element: a forced pass inside the evaluation of Material's bundle, the
page's longest main-thread task (bench/boot.py), and another when it is removed a frame later.
The same rule, keyed on a class set only when the reader switches, is in rendering.css and
palette-switch.js.
"""
from pathlib import Path

from mkdocs.exceptions import PluginError
from mkdocs.plugins import event_priority

RULE = ("[data-md-color-switching] *,[data-md-color-switching] :after,"
        "[data-md-color-switching] :before{transition-duration:0s!important}")


@event_priority(50)  # before subresource_integrity.py hashes the stylesheet
def on_post_build(config):
    for path in (Path(config.site_dir) / "assets" / "stylesheets").glob("palette.*.min.css"):
        css = path.read_text(encoding="utf-8").replace(RULE, "")
        if "data-md-color-switching" in css:
            raise PluginError(f"{path.name}: Material's switching rule changed; update {__name__}")
        path.write_text(css, encoding="utf-8")
