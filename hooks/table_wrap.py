"""Each plain table at the top of a page gets a parent of its own, <div class="gl-table">.

Material wraps every plain table in a horizontal scroller once the page is ready
(components/content/table). Swapping a child of the article for it made Chromium restyle every
rendered element of the article, inside Material's DOMContentLoaded handler: a rule of Chromium's
own stylesheet, `mmultiscripts > mprescripts ~ :nth-child(2n)`, puts each child of any element
under watch. Inside a parent of its own, the swap restyles the table alone. rendering.css keeps
the layout as it was: the parent has no margin and is never skipped; the table (or its
scroller) inside it is skipped off screen, as the bare table was.
"""
import xml.etree.ElementTree as etree

from markdown.extensions import Extension
from markdown.treeprocessors import Treeprocessor


class _WrapTables(Treeprocessor):
    def run(self, root):
        for index, child in enumerate(list(root)):
            if child.tag == "table" and not child.attrib:
                wrapper = etree.Element("div", {"class": "gl-table"})
                wrapper.tail, child.tail = child.tail, None
                root.remove(child)
                wrapper.append(child)
                root.insert(index, wrapper)


class TableWrap(Extension):
    def extendMarkdown(self, md):
        md.treeprocessors.register(_WrapTables(md), "gl_table_wrap", 5)  # after the inline pass (20)


def on_config(config):
    config.markdown_extensions.append(TableWrap())
    return config
