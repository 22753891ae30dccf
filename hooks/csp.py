"""A Content-Security-Policy on every page, as a <meta> so that any static host applies it.

Scripts, workers, fonts, images and connections come from 'self' only. Material for MkDocs
writes three small inline scripts (scope, palette, tab restore) before its bundle can run;
each is allowed by its sha256, computed per page since their text varies with the page depth.
Styles need 'unsafe-inline' for Temml's inline style attributes (matrix cell padding); no script does.
"""
import base64
import hashlib
import re

INLINE_SCRIPT = re.compile(r"<script>(.*?)</script>", re.S)
POLICY = ("default-src 'self'; script-src 'self' 'wasm-unsafe-eval' {hashes}; worker-src 'self'; "
          "style-src 'self' 'unsafe-inline'; img-src 'self' data:; font-src 'self'; "
          "connect-src 'self'; object-src 'none'; base-uri 'self'; form-action 'self'")


def sha256(source: str) -> str:
    return "'sha256-" + base64.b64encode(hashlib.sha256(source.encode("utf-8")).digest()).decode() + "'"


def with_policy(html: str) -> str:
    hashes = " ".join(sorted({sha256(s) for s in INLINE_SCRIPT.findall(html)}))
    meta = f'<meta http-equiv="Content-Security-Policy" content="{POLICY.format(hashes=hashes)}">'
    return html.replace("<head>", "<head>\n    " + meta, 1)


def on_post_page(output, page, config):
    return with_policy(output)


# 404.html is a static template, not a page: it arrives here (as does sitemap.xml, left alone).
def on_post_template(output, template_name, config):
    return with_policy(output) if template_name.endswith(".html") else output
