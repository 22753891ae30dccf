"""The build hooks on their own: shortcodes, prerendered markup, vendored-file checks."""
import base64
import hashlib
import json
import os
import re
import shutil
import subprocess
import sys
from html import unescape
from types import SimpleNamespace

import pytest
from mkdocs.exceptions import PluginError

from hooks import (csp, language_links, material_a11y, math_prerender, palette_switch, table_wrap,
                   vendor_assets, widget_shortcodes)
from hooks.strings import STRINGS
from tests.conftest import ROOT
from widgets import api

SHORTCODE = "<!-- md:widget frame-explorer order=zxy frame=extrinsic a1=-45 a2=12.5 a3=170 -->"


def page(lang="zh"):
    return SimpleNamespace(file=SimpleNamespace(locale=lang, src_uri=f"article.{lang}.md"))


def expand(html, lang="zh"):
    return widget_shortcodes.on_page_content(html, page(lang), None, None)


def cells(html, name):
    table = re.search(rf'data-matrix="{name}".*?</table>', html, re.S).group(0)
    return [unescape(c) for c in re.findall(r'<td data-cell="\d">(.*?)</td>', table)]


def test_shortcode_is_prerendered_with_the_same_numbers_cpython_computes():
    html = expand(f"<p>before</p>\n{SHORTCODE}\n<p>after</p>")
    data = api.call("frame-explorer", {"order": "zxy", "frame": "extrinsic", "a1": -45, "a2": 12.5, "a3": 170})
    assert 'data-widget="frame-explorer" data-state="static"' in html
    for name in ("R1", "R2", "R3", "E"):
        assert cells(html, name) == data["matrices"][name]
    assert html.startswith("<p>before</p>") and html.endswith("<p>after</p>")
    assert 'name="a2" min="-180" max="180" value="12.5"' in html
    assert '<option value="zxy" selected>' in html and '<option value="extrinsic" selected>' in html


def test_each_language_gets_its_own_labels():
    zh, en = expand(SHORTCODE, "zh"), expand(SHORTCODE, "en")
    assert "旋转顺序" in zh and "Rotation order" not in zh
    assert "Rotation order" in en and "旋转顺序" not in en
    widget = re.search(r'data-widget="frame-explorer"[^>]* data-messages="([^"]*)"', en).group(1)
    assert json.loads(unescape(widget))["input-empty"] == "Enter an angle in degrees."
    engine = re.search(r'data-role="engine"[^>]* data-messages="([^"]*)"', zh).group(1)
    assert json.loads(unescape(engine))["error-load"] == "有文件没能加载。"


def test_a_page_gets_one_engine_status_with_its_first_widget():
    html = expand(f"<p>text</p>\n{SHORTCODE}\n<p>more</p>\n{SHORTCODE}", "en")
    assert html.count('data-role="engine"') == 1 and len(re.findall(r'\srole="status"', html)) == 1
    assert html.index("<p>text</p>") < html.index('data-role="engine"') < html.index("data-widget=")
    # The second widget comes with nothing before it: the status is not repeated, not even as text.
    assert re.search(r'<p>more</p>\n\s*<div class="gl-widget" id="frame-explorer-2"', html)
    assert "Static preview" in html
    assert expand("<p>no widget</p>") == "<p>no widget</p>"


def test_every_string_reaches_the_page_as_text_never_as_markup(monkeypatch):
    monkeypatch.setitem(STRINGS["en"], "order", '<b>"order"</b> & co')
    html = expand(SHORTCODE, "en")
    assert "&lt;b&gt;&#34;order&#34;&lt;/b&gt; &amp; co" in html and "<b>" not in html


def test_two_widgets_on_a_page_get_distinct_ids():
    html = expand(f"{SHORTCODE}\n{SHORTCODE}")
    ids = re.findall(r'\bid="([^"]+)"', html)
    assert len(ids) == len(set(ids)) > 0


@pytest.mark.parametrize("code, message", [
    ("<!-- md:widget no-such-widget a1=1 -->",
     "article.zh.md: unknown widget 'no-such-widget' in '<!-- md:widget no-such-widget a1=1 -->'"),
    ("<!-- md:widget frame-explorer zoom=2 -->", "article.zh.md: widget 'frame-explorer': unknown-param zoom='2'"),
    ("<!-- md:widget frame-explorer a1=200 -->", "article.zh.md: widget 'frame-explorer': out-of-range a1=200.0"),
    ("<!-- md:widget frame-explorer a1=abc -->", "article.zh.md: widget 'frame-explorer': not-a-number a1='abc'"),
    ("<!-- md:widget frame-explorer order=xxz -->",
     "article.zh.md: widget 'frame-explorer': unknown-value order='xxz'"),
    # Only the first `=` parts a pair: the rest belongs to the value.
    ("<!-- md:widget frame-explorer a1=1=2 -->", "article.zh.md: widget 'frame-explorer': not-a-number a1='1=2'"),
    # A picture: only of a widget that has one, with parameters it takes, one of each kind a page.
    ("<!-- md:picture frame-explorer -->", "article.zh.md: no picture of 'frame-explorer' in '<!-- md:picture frame-explorer -->'"),
    ("<!-- md:picture gimbal-lock-lab theta=200 -->", "article.zh.md: picture 'gimbal-lock-lab': out-of-range theta=200.0"),
    ("<!-- md:picture gimbal-lock-lab -->\n<!-- md:picture gimbal-lock-lab -->",
     "article.zh.md: a second picture of 'gimbal-lock-lab': a page has one of each"),
])
def test_bad_shortcodes_fail_the_build_naming_the_page_and_what_is_wrong(code, message):
    with pytest.raises(PluginError) as err:
        expand(code)
    assert str(err.value) == message


@pytest.mark.parametrize("markdown", [
    "# Title\n\nText that names md:widget in prose.\n\n<!-- a note for authors -->\n",
    f"Before.\n\n{SHORTCODE}\n\nAfter.\n",
])
def test_markdown_without_a_malformed_shortcode_passes_unchanged(markdown):
    assert widget_shortcodes.on_page_markdown(markdown, page(), None, None) == markdown


def test_malformed_shortcode_fails_instead_of_vanishing():
    with pytest.raises(PluginError, match="malformed widget shortcode"):
        widget_shortcodes.on_page_markdown("<!-- md:widget frame-explorer a1 = 3 -->", page(), None, None)
    with pytest.raises(PluginError, match="malformed picture shortcode"):
        widget_shortcodes.on_page_markdown("<!-- md:picture gimbal-lock-lab theta = 3 -->", page(), None, None)


@pytest.fixture
def vendor_copy(tmp_path, monkeypatch):
    vendor = tmp_path / "vendor"
    vendor.mkdir()
    for f in vendor_assets.PYODIDE.iterdir():
        if f.suffix in (".json", ".whl"):
            shutil.copy2(f, vendor / f.name)
    monkeypatch.setattr(vendor_assets, "PYODIDE", vendor)
    (tmp_path / "site").mkdir()
    return vendor


# Each lockfile names one wheel: Pyodide's the upstream one, the site's the trimmed one.
UPSTREAM, TRIMMED = "pyodide-lock.json", "site-lock.json"


def numpy_entry(vendor, lockfile: str) -> dict:
    return json.loads((vendor / lockfile).read_text())["packages"]["numpy"]


def wheel_of(vendor, lockfile: str):
    return vendor / numpy_entry(vendor, lockfile)["file_name"]


def test_the_site_lockfile_names_the_trimmed_wheel_by_its_own_hash(vendor_copy):
    dest = vendor_copy.parent / "site"
    lock = vendor_assets.site_lockfile(dest)
    entry = lock["packages"]["numpy"]
    assert list(lock["packages"]) == ["numpy"]
    assert entry["file_name"] == wheel_of(vendor_copy, UPSTREAM).name.replace("numpy-2.0.2-", "numpy-2.0.2-0site-")
    assert hashlib.sha256((dest / entry["file_name"]).read_bytes()).hexdigest() == entry["sha256"]
    assert [p.name for p in dest.iterdir()] == [entry["file_name"]]


def test_the_trimmed_wheel_holds_upstream_files_unchanged_and_a_true_record(vendor_copy):
    import base64
    import zipfile
    trimmed = wheel_of(vendor_copy, TRIMMED)
    with zipfile.ZipFile(wheel_of(vendor_copy, UPSTREAM)) as up, zipfile.ZipFile(trimmed) as z:
        names = z.namelist()
        record_name = next(n for n in names if n.endswith(".dist-info/RECORD"))
        record = z.read(record_name).decode().splitlines()
        for name in names:
            if name != record_name:
                assert z.read(name) == up.read(name), name
        assert len(record) == len(names) and record[-1] == f"{record_name},,"
        for line in record[:-1]:
            name, digest, size = line.split(",")
            data = z.read(name)
            assert digest == "sha256=" + base64.urlsafe_b64encode(hashlib.sha256(data).digest()).rstrip(b"=").decode()
            assert int(size) == len(data)
        sources = {n for n in up.namelist() if n.endswith(".py") and "/tests/" not in n}
        assert sources <= set(names)  # only compiled modules, stubs, headers and tests are left out
        assert "numpy/_core/_multiarray_umath.cpython-312-wasm32-emscripten.so" in names
        assert not [n for n in names if n.startswith("numpy/random/") and n.endswith(".so")]
        assert len(names) < len(up.namelist()) and trimmed.stat().st_size < wheel_of(vendor_copy, UPSTREAM).stat().st_size


@pytest.mark.parametrize("lockfile", [UPSTREAM, TRIMMED])
def test_a_corrupted_wheel_fails_naming_the_file_its_lockfile_and_both_hashes(vendor_copy, lockfile):
    wheel = wheel_of(vendor_copy, lockfile)
    wheel.write_bytes(wheel.read_bytes()[:-1] + b"!")
    bad = hashlib.sha256(wheel.read_bytes()).hexdigest()
    want = numpy_entry(vendor_copy, lockfile)["sha256"]
    with pytest.raises(PluginError, match=f"{wheel.name}: sha256 {bad} does not match {lockfile}'s {want}"):
        vendor_assets.site_lockfile(vendor_copy.parent / "site")


@pytest.mark.parametrize("lockfile", [UPSTREAM, TRIMMED])
def test_a_missing_wheel_fails_naming_the_file(vendor_copy, lockfile):
    wheel = wheel_of(vendor_copy, lockfile)
    wheel.unlink()
    with pytest.raises(PluginError, match=f"vendored file missing: .*{re.escape(wheel.name)}"):
        vendor_assets.site_lockfile(vendor_copy.parent / "site")


def test_math_is_typeset_at_build_time():
    html = ('<p><span class="arithmatex">\\(R_x(\\theta) &lt; 1\\)</span></p>'
            '<div class="arithmatex">\\[E = R_z R_y R_x\\]</div>')
    out = math_prerender.on_page_content(html, page(), None, None)
    assert out.count("<math") == 2 and out.count('<math display="block"') == 1
    assert "\\(" not in out and "\\[" not in out and "merror" not in out
    # R_x(θ) < 1, element by element; no TeX annotation (the formula is written once).
    assert ('<msub><mi>R</mi><mi>x</mi></msub><mrow><mo fence="true" form="prefix" stretchy="false">(</mo>'
            '<mi>θ</mi><mo fence="true" form="postfix" stretchy="false">)</mo></mrow><mo>&lt;</mo></mrow><mrow><mn>1</mn>') in out
    assert "annotation" not in out


def test_an_inline_formula_may_break_after_each_top_level_relation_and_operator_as_in_tex():
    # Each line's piece is a top-level <mrow> (temml.css wraps them); a display formula is one piece.
    inline = math_prerender.on_page_content('<span class="arithmatex">\\(a = b + c_{k+1}\\)</span>', page(), None, None)
    assert inline == ('<span class="arithmatex"><math><mrow><mi>a</mi><mo>=</mo></mrow><mrow><mi>b</mi><mo>+</mo></mrow>'
                      '<mrow><msub><mi>c</mi><mrow><mi>k</mi><mo lspace="0em" rspace="0em">+</mo><mn>1</mn></mrow></msub>'
                      '</mrow></math></span>')
    display = math_prerender.on_page_content('<div class="arithmatex">\\[a = b + c\\]</div>', page(), None, None)
    assert display.count("<mrow>") == 1


def test_operators_in_scripts_are_set_tight_as_in_tex():
    out = math_prerender.on_page_content('<span class="arithmatex">\\(M_{k+1} = k+1\\)</span>', page(), None, None)
    script, baseline = out.split('<mo>=</mo>')
    assert '<mo lspace="0em" rspace="0em">+</mo>' in script
    assert "<mo>+</mo>" in baseline and "lspace" not in baseline


def test_display_math_is_a_focusable_block_and_inline_math_a_plain_span():
    html = '<span class="arithmatex">\\(a\\)</span><div class="arithmatex">\\[b\\]</div>'
    out = math_prerender.on_page_content(html, page(), None, None)
    span, div = out.split('<div class="arithmatex"')
    assert span.startswith('<span class="arithmatex"><math>') and 'display="block"' not in span
    # A wide formula scrolls sideways; tabindex lets the keyboard scroll it too.
    assert div.startswith(' tabindex="0"><math display="block"') and div.endswith("</math></div>")


# The formulas hold Chinese (\text{...}), and Temml writes it back as UTF-8 whatever the locale says.
TYPESET_IN_ASCII_LOCALE = """
from types import SimpleNamespace
from hooks import math_prerender
page = SimpleNamespace(file=SimpleNamespace(src_uri="article.zh.md"))
print(ascii(math_prerender.on_page_content('<span class="arithmatex">\\\\(\\\\text{\\u4e07\\u5411\\u9501}\\\\)</span>',
                                            page, None, None)))
"""


def test_math_in_chinese_is_typeset_under_an_ascii_locale_too():
    inline = '<span class="arithmatex">\\(\\text{万向锁}\\)</span>'
    assert "万向锁</mtext>" in math_prerender.on_page_content(inline, page(), None, None)
    env = {**os.environ, "LC_ALL": "C", "PYTHONCOERCECLOCALE": "0", "PYTHONUTF8": "0"}
    run = subprocess.run([sys.executable, "-c", TYPESET_IN_ASCII_LOCALE], cwd=ROOT, env=env, capture_output=True,
                         text=True, encoding="utf-8")
    assert run.returncode == 0, run.stderr
    assert ascii("万向锁</mtext>")[1:-1] in run.stdout


def test_bad_tex_fails_the_build_naming_the_formula():
    with pytest.raises(PluginError, match=r"article\.zh\.md: temml: .*\n  in: \\frac\{1\}"):
        math_prerender.on_page_content('<span class="arithmatex">\\(\\frac{1}\\)</span>', page(), None, None)


def test_an_id_given_in_the_shortcode_is_not_a_widget_parameter_and_names_the_widgets_elements():
    html = expand("<!-- md:widget frame-explorer id=explorer a1=-45 -->")
    assert 'id="explorer-a1"' in html and 'value="-45"' in html


@pytest.mark.parametrize("code, needle", [
    ("<!-- md:widget frame-explorer id=Explorer -->", "id 'Explorer' must be"),
    ("<!-- md:widget frame-explorer id=a.b -->", "id 'a.b' must be"),
    ("<!-- md:widget frame-explorer id=x -->\n<!-- md:widget commutativity id=x -->", "id 'x' is already used"),
    ("<!-- md:widget frame-explorer id=frame-explorer-2 -->\n<!-- md:widget frame-explorer -->",
     "id 'frame-explorer-2' is already used"),
    ('<h2 id="lock">Lock</h2>\n<!-- md:widget frame-explorer id=lock -->', "id 'lock' is already used"),
])
def test_a_malformed_or_repeated_widget_id_fails_the_build(code, needle):
    with pytest.raises(PluginError, match=re.escape(needle)) as err:
        expand(code)
    assert str(err.value).startswith("article.zh.md: widget ")


def widget_ids(html: str) -> list:
    """(widget name, root id) of each widget root, in page order."""
    roots = re.findall(r"<[a-z]+\b[^>]*\bdata-widget=\"[^\"]+\"[^>]*>", html)
    return [(re.search(r'data-widget="([^"]+)"', tag).group(1), re.search(r'\bid="([^"]+)"', tag).group(1))
            for tag in roots]


def test_widget_ids_are_unique_stable_and_the_same_in_both_languages():

    zh = (ROOT / "docs" / "article.zh.md").read_text(encoding="utf-8")
    en = (ROOT / "docs" / "article.en.md").read_text(encoding="utf-8")
    ids = widget_ids(expand(zh, "zh"))
    assert len(ids) == len(widget_shortcodes.SHORTCODE.findall(zh)) > 1
    assert len({uid for _, uid in ids}) == len(ids)
    assert widget_ids(expand(en, "en")) == ids, "a link works in either language"
    assert widget_ids(expand(zh, "zh")) == ids
    # Its name and rank among its kind: a widget of another kind added before it moves nothing.
    assert all(uid.startswith(name + "-") for name, uid in ids)
    moved = widget_ids(expand("<!-- md:widget commutativity -->\n" + zh, "zh"))
    assert [pair for pair in moved if pair[0] != "commutativity"] == [p for p in ids if p[0] != "commutativity"]


def test_an_id_given_in_the_shortcode_is_the_roots_id():
    assert widget_ids(expand("<!-- md:widget frame-explorer id=explorer -->\n<!-- md:widget frame-explorer -->")) == [
        ("frame-explorer", "explorer"), ("frame-explorer", "frame-explorer-2")]


# --- the hooks that rewrite every built page -----------------------------------------------------

SEARCH = '<div class="md-search" data-md-component="search" role="dialog">'


@pytest.mark.parametrize("lang, label", [("zh", "搜索"), ("en", "Search")])
def test_the_search_dialog_is_named_in_the_pages_language(lang, label):
    out = material_a11y.on_post_page(f"<body>{SEARCH}{SEARCH}</body>", page(lang), None)
    named = f'<div class="md-search" data-md-component="search" role="dialog" aria-label="{label}">'
    assert out == f"<body>{named}{SEARCH}</body>"  # the dialog is named once, the first


# mkdocs-static-i18n may tag a file with `locale = None`, and a file it never saw has no `locale` at all.
@pytest.mark.parametrize("file", [SimpleNamespace(locale=None, src_uri="a.md"), SimpleNamespace(src_uri="a.md")])
def test_a_page_without_a_locale_takes_the_themes_language(file):
    untagged, english = SimpleNamespace(file=file), SimpleNamespace(theme={"language": "en"})
    assert 'aria-label="Search"' in material_a11y.on_post_page(SEARCH, untagged, english)
    html = widget_shortcodes.on_page_content(SHORTCODE, untagged, english, None)
    assert "Rotation order" in html and "旋转顺序" not in html


def test_the_csp_allows_exactly_the_pages_inline_scripts_by_their_sha256():
    inline = ["var a = 1 < 2;", "document.documentElement.classList.add('js')", "var a = 1 < 2;"]
    html = ("<html><head><title>t</title>" + "".join(f"<script>{s}</script>" for s in inline)
            + '<script src="assets/x.js" async></script></head><body></body></html>')
    out = csp.on_post_page(html, page(), None)
    head, rest = out.split("\n    ", 1)
    assert head == "<html><head>" and rest.startswith('<meta http-equiv="Content-Security-Policy" content="')
    policy = re.search(r'content="([^"]*)"', rest).group(1)
    directives = dict((d.split()[0], d.split()[1:]) for d in policy.split("; "))
    digest = {s: "'sha256-" + base64.b64encode(hashlib.sha256(s.encode()).digest()).decode() + "'" for s in inline}
    assert directives["script-src"] == ["'self'", "'wasm-unsafe-eval'", *sorted(set(digest.values()))]
    for name in ("default-src", "worker-src", "font-src", "connect-src", "base-uri", "form-action"):
        assert directives[name] == ["'self'"]
    assert directives["object-src"] == ["'none'"] and directives["img-src"] == ["'self'", "data:"]
    assert "'unsafe-eval'" not in policy and out.endswith(html[len("<html><head>"):])


def test_a_page_with_no_inline_script_allows_none():
    out = csp.on_post_page("<head></head>", page(), None)
    assert "script-src 'self' 'wasm-unsafe-eval' ;" in out and "sha256" not in out


def test_the_policy_goes_into_the_first_head_only():
    # A later "<head>" (here in an inline script's text) is the page's content, not a second head.
    html = "<html><head></head><body><script>const t = '<head>';</script></body></html>"
    out = csp.on_post_page(html, page(), None)
    assert out.count("Content-Security-Policy") == 1 and out.startswith("<html><head>\n    <meta http-equiv=")
    assert out.endswith("</head><body><script>const t = '<head>';</script></body></html>")


def test_the_404_template_gets_the_policy_and_the_sitemap_is_left_alone():
    html = "<html><head></head><body><script>history.back()</script></body></html>"
    out = csp.on_post_template(html, "404.html", None)
    digest = "'sha256-" + base64.b64encode(hashlib.sha256(b"history.back()").digest()).decode() + "'"
    assert f"script-src 'self' 'wasm-unsafe-eval' {digest};" in out
    assert out == html.replace("<head>", "<head>\n    " + re.search(r"<meta [^>]*>", out).group(0), 1)
    sitemap = '<?xml version="1.0"?><urlset><url><loc>https://example.org/<head></loc></url></urlset>'
    assert csp.on_post_template(sitemap, "sitemap.xml", None) == sitemap
    assert csp.on_post_template(sitemap, "sitemap.xml.gz", None) == sitemap


SWITCHER = '<a href="{}" hreflang="{}" class="md-select__link">'
ALTERNATE = '\n    <link rel="alternate" href="/en/article/" hreflang="en">'


@pytest.mark.parametrize("url, target, expected", [
    ("article/", "/en/article/", "../en/article/"),
    ("en/article/", "/article/", "../../article/"),
    ("", "/en/", "en/"),
    ("en/", "/", "../"),
    ("", "/", "./"),
    ("404.html", "/en/404.html", "en/404.html"),
])
def test_language_links_are_relative_to_the_page_and_head_alternates_go(url, target, expected):
    html = f"<head>{ALTERNATE}</head><nav>{SWITCHER.format(target, 'en')}</nav>"
    out = language_links.on_post_page(html, SimpleNamespace(url=url), None)
    assert out == f"<head></head><nav>{SWITCHER.format(expected, 'en')}</nav>"


def test_the_worker_starts_early_only_on_pages_with_a_widget():
    plain = '<head><meta charset="utf-8"><title>t</title></head><body><p>text</p></body>'
    assert widget_shortcodes.on_post_page(plain, SimpleNamespace(url="article/"), None) == plain
    html = '<head><meta charset="utf-8"><title>t</title></head><body><div data-widget="x"></div></body>'
    out = widget_shortcodes.on_post_page(html, SimpleNamespace(url="en/article/"), None)
    head = out.split("<title>")[0]
    # <html> marked first (the status's sentence before the runtime speaks); then no worker, and no
    # "starting", when the browser asks to save data: the runtime starts one at the first touch.
    assert head.startswith('<head><meta charset="utf-8"><script>const html=document.documentElement;'
                           'html.classList.add("gl-script");try{if(navigator.connection&&'
                           'navigator.connection.saveData)throw 0;html.classList.add("gl-starting");'
                           'const worker=new Worker(')
    assert 'new Worker("../../assets/widgets/worker.js")' in head
    # state.js deferred, so that it has run when the async runtime attaches the widgets.
    assert head.endswith('<script src="../../assets/widgets/state.js" defer></script>'
                         '<script src="../../assets/widgets/runtime.js" async></script>')
    assert out.count("<script") == 3


def test_the_scripts_follow_the_first_charset_only():
    # A second charset tag (say in an embedded example's text) is content: the scripts load once.
    html = '<head><meta charset="utf-8"></head><body><div data-widget="x"></div><meta charset="utf-8"></body>'
    out = widget_shortcodes.on_post_page(html, SimpleNamespace(url="article/"), None)
    assert out.count("<script") == 3 and out.endswith('<div data-widget="x"></div><meta charset="utf-8"></body>')


def palette_css(tmp_path, css):
    sheets = tmp_path / "assets" / "stylesheets"
    sheets.mkdir(parents=True)
    (sheets / "palette.0123abcd.min.css").write_text(css, encoding="utf-8")
    return SimpleNamespace(site_dir=str(tmp_path)), sheets / "palette.0123abcd.min.css"


def test_materials_switching_rule_is_taken_out_and_the_rest_kept(tmp_path):
    config, path = palette_css(tmp_path, f"a{{color:red}}{palette_switch.RULE}b{{color:blue}}")
    palette_switch.on_post_build(config)
    palette_switch.on_post_build(config)  # each language's build runs it: the second finds it done
    assert path.read_text(encoding="utf-8") == "a{color:red}b{color:blue}"


def test_a_switching_rule_written_otherwise_fails_the_build(tmp_path):
    config, _ = palette_css(tmp_path, "[data-md-color-switching] *{transition:none}")
    with pytest.raises(PluginError, match="switching rule changed"):
        palette_switch.on_post_build(config)


def wrap_tables(source):
    import markdown
    return markdown.markdown(source, extensions=["tables", "admonition", table_wrap.TableWrap()])


TABLE = "| a | b |\n| --- | --- |\n| 1 | 2 |"


def test_a_plain_table_at_the_top_of_a_page_gets_a_parent_of_its_own_and_what_follows_stays():
    html = wrap_tables(f"Before.\n\n{TABLE}\n\nAfter.")
    assert re.fullmatch(r'<p>Before\.</p>\n<div class="gl-table"><table>\n.*</table></div>\n<p>After\.</p>', html, re.S), html
    assert html.count("<td>") == 2


def test_a_table_with_a_class_or_inside_another_block_is_left_alone():
    # Material's scroller goes only round tables without a class; inside a block, the swap restyles that block alone.
    import xml.etree.ElementTree as etree
    root = etree.fromstring('<div><table class="grid"><tr><td>1</td></tr></table><p>x</p></div>')
    table_wrap._WrapTables(None).run(root)
    assert [child.tag for child in root] == ["table", "p"]
    nested = wrap_tables("!!! note\n\n" + "\n".join("    " + line for line in TABLE.splitlines()))
    assert '<div class="admonition note">' in nested and "<table>" in nested and "gl-table" not in nested
