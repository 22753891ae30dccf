"""The strict build of the real site, and what it wrote."""
import hashlib
import html.parser
import json
import re

import pytest

from tests.conftest import ROOT, unzstd
from tests import site_map

# Every page of the site, in both languages, as a built file.
PAGES = [f"{address.lstrip('/')}index.html" for address in site_map.ADDRESSES]
LOADED = re.compile(r'<(?:script|link|img|source|iframe)\b[^>]*\b(?:src|href)="([^"]+)"')


def test_strict_build_passes_without_warnings(built):
    _, log = built
    assert not [line for line in log.splitlines() if "WARNING" in line or "ERROR" in line]


@pytest.mark.parametrize("path", PAGES)
def test_each_language_has_each_page(built, path):
    site, _ = built
    html = (site / path).read_text(encoding="utf-8")
    lang = "en" if path.startswith("en/") else "zh"
    assert f'<html lang="{lang}"' in html


SITE_NAMES = {"zh": "万向锁 · Gimbal Lock, live", "en": "Gimbal Lock, live"}  # mkdocs.yml's, by hand


@pytest.mark.parametrize("path", PAGES + ["404.html"])
def test_each_page_is_titled_and_previewed_with_its_title_description_and_language(built, path):
    site, _ = built
    html = (site / path).read_text(encoding="utf-8")
    lang = "en" if path.startswith("en/") or path == "404.html" else "zh"  # 404.html: the last language built
    title = re.search(r"<title>([^<]*)</title>", html).group(1)
    meta = dict(re.findall(r'<meta (?:property|name)="((?:og|twitter):[a-z_:]+)" content="([^"]*)"', html))
    description = re.search(r'<meta name="description" content="([^"]*)"', html).group(1)
    home = path in ("index.html", "en/index.html", "404.html")
    h1 = re.sub(r'<a class="headerlink".*?</a>|<[^>]+>', "", re.search(r"<h1[^>]*>(.*?)</h1>", html, re.S).group(1)).strip()
    assert title == (SITE_NAMES[lang] if home else f"{h1} - {SITE_NAMES[lang]}"), path
    assert meta == {"og:type": "website" if home else "article", "og:site_name": SITE_NAMES[lang], "og:title": title,
                    "og:description": description, "og:locale": {"zh": "zh_CN", "en": "en_US"}[lang],
                    "twitter:card": "summary"}, path


@pytest.mark.parametrize("path", PAGES)
def test_nothing_is_loaded_from_another_origin(built, path):
    site, _ = built
    html = (site / path).read_text(encoding="utf-8")
    urls = LOADED.findall(html)
    assert urls, "the page loads nothing: the pattern is wrong"
    assert [u for u in urls if re.match(r"(https?:)?//", u)] == []


def test_no_cdn_address_in_config_templates_or_runtime():
    sources = [ROOT / "mkdocs.yml", *(ROOT / "docs" / "assets").rglob("*.*"), *(ROOT / "hooks").glob("*.py")]
    cdn = re.compile(r"jsdelivr|unpkg|cdnjs|googleapis|gstatic|fonts\.google|https?://")
    offenders = [str(p) for p in sources if cdn.search(p.read_text(encoding="utf-8"))]
    assert offenders == []


def test_vendored_runtime_is_in_the_site_and_the_wheel_matches_the_lockfile(built):
    site, _ = built
    pyodide = site / "assets" / "pyodide"
    lock = json.loads((pyodide / "pyodide-lock.json").read_text(encoding="utf-8"))
    numpy = lock["packages"]["numpy"]
    assert lock["info"]["version"] == json.loads((ROOT / "package.json").read_text())["dependencies"]["pyodide"]
    assert hashlib.sha256((pyodide / numpy["file_name"]).read_bytes()).hexdigest() == numpy["sha256"]
    for name in ("pyodide.js", "pyodide.asm.js", "pyodide.asm.wasm", "python_stdlib.zip", "LICENSE.txt"):
        assert (pyodide / name).stat().st_size > 0
    assert (site / "assets" / "math" / "temml-LICENSE.txt").exists()
    assert (site / "assets" / "math" / "stix-two-math.woff2").stat().st_size > 0


def test_the_snapshot_file_leaves_out_exactly_its_all_zero_pages(built):
    import struct
    site, _ = built
    data = unzstd((site / "assets" / "pyodide" / "snapshot.bin.zst").read_bytes())
    length, count = struct.unpack_from("<2I", data)
    pages = struct.unpack_from(f"<{count}I", data, 8)
    page = 65536
    assert pages[0] == 0  # Pyodide's own header
    assert list(pages) == sorted(set(pages)) and pages[-1] < -(-length // page)
    listed = struct.unpack_from("<I", data, 8 + 4 * count)[0]
    offset = 12 + 4 * count + -(-listed // 4) * 4
    for number in pages:
        size = min(page, length - number * page)
        assert any(data[offset:offset + size]), number  # a stored page is never all zeros
        offset += size
    assert offset == len(data)
    assert 0.5 * length < len(data) < length  # a third of the heap or more is zero pages


def test_the_snapshot_lists_numpys_extension_modules_and_the_widgets_it_imported(built):
    import struct
    site, _ = built
    data = unzstd((site / "assets" / "pyodide" / "snapshot.bin.zst").read_bytes())
    count = struct.unpack_from("<I", data, 4)[0]
    listed = struct.unpack_from("<I", data, 8 + 4 * count)[0]
    imported = json.loads(data[12 + 4 * count:12 + 4 * count + listed])
    # Every extension module that numpy-files.zst carries, each with a handle and a table length
    # that grows library by library.
    numpy_files = unzstd((site / "assets" / "pyodide" / "numpy-files.zst").read_bytes())
    head = struct.unpack_from("<I", numpy_files)[0]
    libraries = [f"/lib/python3.12/site-packages/{path}" for path, _ in json.loads(numpy_files[4:4 + head])
                 if path.endswith(".so")]
    assert [library["path"] for library in imported["libraries"]] == libraries != []
    tables = [library["table"] for library in imported["libraries"]]
    assert tables == sorted(set(tables)) and all(library["handle"] > 0 for library in imported["libraries"])
    # The widgets' sources, digested as the worker digests the ones it unpacks (boot.js, sameWidgets).
    digest = hashlib.sha256()
    for path in sorted((ROOT / "widgets").glob("*.py")):
        digest.update(path.name.encode() + b"\0" + path.read_bytes() + b"\0")
    assert imported["widgets"] == digest.hexdigest()


def test_boot_json_holds_the_sha256_of_each_accelerator_as_the_worker_uses_it(built):
    site, _ = built
    pyodide = site / "assets" / "pyodide"
    hashes = json.loads((pyodide / "boot.json").read_text())
    accelerators = {"pyodide.asm.wasm.zst", "pyodide.asm.js.zst", "python_stdlib-site.zip.zst", "snapshot.bin.zst",
                    "numpy-files.zst"}
    assert set(hashes) == accelerators | {"zstd-decoder.wasm"}
    for name in accelerators:
        packed = (pyodide / name).read_bytes()
        assert packed[:4] == b"\x28\xb5\x2f\xfd", name  # a zstd frame, whatever the host does
        assert hashlib.sha256(unzstd(packed)).hexdigest() == hashes[name], name
    # The decoder as served, checked as it is used: not compressed.
    assert hashlib.sha256((pyodide / "zstd-decoder.wasm").read_bytes()).hexdigest() == hashes["zstd-decoder.wasm"]
    # Python's core and its glue are Pyodide's own files, byte for byte, only compressed.
    for name in ("pyodide.asm.wasm", "pyodide.asm.js"):
        assert unzstd((pyodide / f"{name}.zst").read_bytes()) == (pyodide / name).read_bytes()


def test_the_trimmed_standard_library_is_bytecode_of_upstream_modules_only(built):
    import io
    import zipfile
    site, _ = built
    pyodide = site / "assets" / "pyodide"
    upstream = set(zipfile.ZipFile(pyodide / "python_stdlib.zip").namelist())
    trimmed = zipfile.ZipFile(io.BytesIO(unzstd((pyodide / "python_stdlib-site.zip.zst").read_bytes())))
    names = trimmed.namelist()
    assert {"encodings/__init__.pyc", "pyodide/__init__.pyc", "_pyodide/__init__.pyc", "zipfile/__init__.pyc"} <= set(names)
    assert len(names) < len([n for n in upstream if n.endswith(".py")]) / 2
    for info in trimmed.infolist():
        assert info.filename.endswith(".pyc") and info.filename[:-1] in upstream, info.filename
        assert info.compress_type == zipfile.ZIP_STORED  # the file as a whole is compressed
        data = trimmed.read(info)
        assert data[:4] == (3531).to_bytes(2, "little") + b"\r\n", info.filename  # Python 3.12
        assert int.from_bytes(data[4:8], "little") == 0b01, info.filename  # unchecked hash: no source needed


def test_numpys_files_are_the_served_wheels_compiled_modules_and_bytecode_in_place_of_sources(built):
    import struct
    import zipfile
    site, _ = built
    pyodide = site / "assets" / "pyodide"
    image = unzstd((pyodide / "numpy-files.zst").read_bytes())
    (head_length,) = struct.unpack_from("<I", image)
    files, offset = {}, 4 + head_length
    for path, size in json.loads(image[4:offset]):
        files[path] = image[offset:offset + size]
        offset += size
    assert offset == len(image)
    wheel = json.loads((pyodide / "pyodide-lock.json").read_text())["packages"]["numpy"]["file_name"]
    with zipfile.ZipFile(pyodide / wheel) as z:
        served = {name: z.read(name) for name in z.namelist()}
    # Everything of the wheel but its sources, byte for byte: compiled modules and metadata.
    assert {p: d for p, d in files.items() if not p.endswith(".pyc")} == {
        p: d for p, d in served.items() if not p.endswith(".py")}
    compiled = [p for p in files if p.endswith(".pyc")]
    assert "numpy/__init__.pyc" in compiled and "numpy/linalg/__init__.pyc" in compiled and len(compiled) > 50
    for path in compiled:
        assert path[:-1] in served, path  # in place of a source of the wheel
        # Python 3.12's magic number, then a check-free hash-based header (PEP 552: flags 0b01).
        assert files[path][:4] == (3531).to_bytes(2, "little") + b"\r\n", path
        assert struct.unpack_from("<I", files[path], 4)[0] == 0b01, path


def test_widgets_zip_holds_exactly_the_package_sources(built):
    import zipfile
    site, _ = built
    with zipfile.ZipFile(site / "assets" / "widgets" / "widgets.zip") as z:
        names = sorted(z.namelist())
        assert names == sorted(f"widgets/{p.name}" for p in (ROOT / "widgets").glob("*.py"))
        assert z.read("widgets/rotations.py") == (ROOT / "widgets" / "rotations.py").read_bytes()


def test_chinese_search_index_is_segmented_with_jieba(built):
    site, _ = built
    index = json.loads((site / "search" / "search_index.json").read_text(encoding="utf-8"))
    assert "zh" in index["config"]["lang"]
    chinese = " ".join(d["text"] for d in index["docs"] if re.search(r"[\u4e00-\u9fff]", d["text"]))
    assert "\u200b" in chinese  # jieba's word boundaries, which lunr splits on


@pytest.mark.parametrize("path", ["search/search_index.json", "en/search/search_index.json"])
def test_the_search_index_is_written_in_utf8_not_in_ascii_escapes(built, path):
    # hooks/search_index.py: six bytes for each escaped Chinese character become UTF-8's three.
    site, _ = built
    raw = (site / path).read_bytes()
    index = json.loads(raw.decode("utf-8"))
    assert not re.search(rb"\\u[4-9][0-9a-f]{3}", raw)
    assert len(raw) < 1.2 * len(json.dumps(index, ensure_ascii=False, separators=(",", ":")).encode())


def test_each_language_has_a_search_index_of_its_own_pages(built):
    site, _ = built
    zh = json.loads((site / "search/search_index.json").read_text(encoding="utf-8"))["docs"]
    en = json.loads((site / "en/search/search_index.json").read_text(encoding="utf-8"))["docs"]
    # Each holds its language's pages, every section of them, located from its language's folder.
    for docs, title in ((zh, "万向锁"), (en, "Gimbal lock")):
        assert {d["location"].split("#")[0] for d in docs} == {site_map.PAGES[p]["zh"].lstrip("/") for p in site_map.ORDER}
        titles = [d["title"].replace("\u200b", "") for d in docs if d["location"] == "article/"]  # jieba's word breaks
        assert len(titles) == 1 and title in titles[0], titles
        assert len(docs) >= 20
    assert "欧拉角".encode() in (site / "search/search_index.json").read_bytes()
    assert not [d for d in zh if d["title"].startswith("Gimbal lock:")]  # the English article's title
    assert not [d for d in en if "欧拉角" in d["title"].replace("\u200b", "")]


@pytest.mark.parametrize("path, base", [("index.html", "."), ("article/index.html", ".."), ("recovery/index.html", ".."),
                                        ("en/index.html", "."), ("en/article/index.html", ".."),
                                        ("en/no-escape/index.html", "..")])
def test_materials_base_is_each_languages_own_folder_where_its_search_index_is(built, path, base):
    site, _ = built
    config = re.search(r'<script id="__config" type="application/json">(.*?)</script>', (site / path).read_text(encoding="utf-8"))
    assert json.loads(config.group(1))["base"] == base


def test_math_is_typeset_into_the_html(built):
    site, _ = built
    for path in ("article/index.html", "en/article/index.html"):
        html = (site / path).read_text(encoding="utf-8")
        assert html.count('<math display="block"') >= 10
        assert "<merror" not in html and "temml-error" not in html
        assert "katex" not in html  # each formula written once, as MathML
        assert not re.search(r'class="arithmatex">\\[(\[]', html)


# MathML elements whose children are a fixed number of arguments; Firefox logs a console error
# for any other count (KaTeX wrote \\sigma_{\\min} as <msub> with three: \\mathrm{min} instead).
MATHML_ARITY = {"msub": 2, "msup": 2, "msubsup": 3, "mfrac": 2, "mover": 2, "munder": 2, "munderover": 3,
                "mroot": 2}


class MathMLArity(html.parser.HTMLParser):
    def __init__(self):
        super().__init__()
        self.open, self.wrong = [], []

    def handle_starttag(self, tag, attrs):
        if self.open:
            self.open[-1][1].append(tag)
        self.open.append((tag, []))

    def handle_startendtag(self, tag, attrs):
        if self.open:
            self.open[-1][1].append(tag)

    def handle_endtag(self, tag):
        while self.open:
            name, children = self.open.pop()
            if MATHML_ARITY.get(name, len(children)) != len(children):
                self.wrong.append((name, children))
            if name == tag:
                break


@pytest.mark.parametrize("path", PAGES)
def test_every_mathml_element_has_as_many_children_as_its_arguments(built, path):
    site, _ = built
    parser = MathMLArity()
    parser.feed((site / path).read_text(encoding="utf-8"))
    assert parser.wrong == []


def test_no_widget_shortcode_is_left_in_the_output(built):
    site, _ = built
    for path in PAGES:
        assert "md:widget" not in (site / path).read_text(encoding="utf-8")


@pytest.mark.parametrize("path", PAGES)
def test_scripts_and_stylesheets_carry_the_integrity_of_the_file_served(built, path):
    import base64
    site, _ = built
    page = site / path
    tags = re.findall(r'<(?:script|link rel="stylesheet")[^>]*?(?:src|href)="([^"]+)" integrity="([^"]+)"',
                      page.read_text(encoding="utf-8"))
    assert len(tags) >= 5  # Material's bundle and styles, the math CSS, the widget runtime and CSS
    for url, sri in tags:
        body = (page.parent / url).resolve().read_bytes()
        assert sri == "sha384-" + base64.b64encode(hashlib.sha384(body).digest()).decode(), url


def test_every_built_html_file_has_a_csp_that_allows_exactly_its_inline_scripts(built):
    import base64
    site, _ = built
    files = sorted(site.rglob("*.html"))
    assert site / "404.html" in files and len(files) >= 5
    for file in files:
        html = file.read_text(encoding="utf-8")
        policies = re.findall(r'<meta http-equiv="Content-Security-Policy" content="([^"]+)">', html)
        assert len(policies) == 1, file
        assert html.index(policies[0]) < html.index("<script"), f"{file}: the policy must come before any script"
        script_src = re.search(r"script-src ([^;]+)", policies[0]).group(1).split()
        inline = {"'sha256-" + base64.b64encode(hashlib.sha256(s.encode()).digest()).decode() + "'"
                  for s in re.findall(r"<script>(.*?)</script>", html, re.S)}
        assert inline and inline == {s for s in script_src if s.startswith("'sha256-")}, file
        assert "'unsafe-inline'" not in script_src and "'unsafe-eval'" not in script_src


@pytest.mark.parametrize("path", ["article/index.html", "en/article/index.html"])
def test_each_plain_table_of_the_article_has_a_parent_of_its_own(built, path):
    # Material's scroller then swaps in there, not as a child of the article (hooks/table_wrap.py).
    site, _ = built
    html = (site / path).read_text(encoding="utf-8")
    # Two plain tables: the names of the angles and the conventions.
    assert html.count("<table>") == html.count('<div class="gl-table"><table>') == 2


def test_no_stylesheet_has_a_rule_on_the_attribute_materials_palette_sets_at_load(built):
    # Setting it would restyle every rendered element in the page's longest task, and again when removed.
    site, _ = built
    sheets = list((site / "assets").rglob("*.css"))
    assert any(p.name.startswith("palette.") for p in sheets)
    assert [p.name for p in sheets if "data-md-color-switching" in p.read_text(encoding="utf-8")] == []
    assert ".gl-palette-switching *" in (site / "assets/stylesheets/rendering.css").read_text(encoding="utf-8")
