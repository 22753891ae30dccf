"""The widgets' programs cut into coloured pieces: [class, text] pairs, whose texts joined are the
program. The classes are Pygments' short names, which Material colours inside `.highlight` in
both palettes; "" is plain text. The same pieces are prerendered at build time and sent by the
worker with each new program, so no script in the browser parses code."""
import re

from .library_snippets import LANGUAGE

_NUMBER = r"(?P<mf>(?<![\w.])(?:\d+\.?\d*|\.\d+)(?:[eE][+-]?\d+)?[fFdDuUlL]?(?!\w))"
_NAME = r"(?P<name>[A-Za-z_]\w*)"
_DOUBLE = r'"(?:\\.|[^"\\\n])*"'
_SINGLE = r"'(?:\\.|[^'\\\n])*'"

# Each language: its comments, strings and numbers in the order they are tried, and its words.
_GRAMMAR = {
    "python": (r'(?P<c1>#[^\n]*)|(?P<sd>"""[\s\S]*?"""|\'\'\'[\s\S]*?\'\'\')'
               rf"|(?P<s2>[fFrRbB]{{0,2}}{_DOUBLE})|(?P<s1>[fFrRbB]{{0,2}}{_SINGLE})"),
    "javascript": rf"(?P<c1>//[^\n]*)|(?P<cm>/\*[\s\S]*?\*/)|(?P<s2>{_DOUBLE})|(?P<s1>{_SINGLE}|`[^`]*`)",
    "cpp": rf"(?P<c1>//[^\n]*)|(?P<cm>/\*[\s\S]*?\*/)|(?P<cp>^[ \t]*#[^\n]*)|(?P<s2>{_DOUBLE})|(?P<sc>{_SINGLE})",
    "csharp": rf"(?P<c1>//[^\n]*)|(?P<cm>/\*[\s\S]*?\*/)|(?P<s2>\$?{_DOUBLE})|(?P<sc>{_SINGLE})",
    # MATLAB's ' after a name is the transpose (R.'): only its double-quoted strings are read.
    "matlab": r'(?P<c1>%[^\n]*)|(?P<s2>"(?:""|[^"\n])*")',
}
_WORDS = {
    "python": {"kn": "import from as", "kc": "True False None",
               "k": "and assert break class continue def del elif else except finally for global if in is "
                    "lambda nonlocal not or pass raise return try while with yield",
               "nb": "print range len abs round float int list zip enumerate sum min max"},
    "javascript": {"kn": "import from export", "kc": "true false null undefined",
                   "k": "const let var for if else return new function class of in while",
                   "nb": "console Math"},
    "cpp": {"kn": "using namespace", "kc": "true false nullptr",
            "k": "const constexpr return for if else auto static struct class while",
            "kt": "int double float void bool char"},
    "csharp": {"kn": "using", "kc": "true false null",
               "k": "public private static class new var for if else return while",
               "kt": "int double float void bool"},
    "matlab": {"k": "for end if else elseif function while return"},
}
_LEXERS = {lang: re.compile(f"{grammar}|{_NUMBER}|{_NAME}", re.M) for lang, grammar in _GRAMMAR.items()}
_CLASS_OF_WORD = {lang: {w: cls for cls, words in sets.items() for w in words.split()}
                  for lang, sets in _WORDS.items()}
# A name right after these is the one being defined: coloured as a function or class name.
_DEFINES = {"def": "nf", "class": "nc", "function": "nf"}


def pieces(text: str, language: str) -> list:
    """`text` as [class, text] pairs in order, adjacent plain pieces merged."""
    lexer, words = _LEXERS[language], _CLASS_OF_WORD[language]
    out, at, defining = [], 0, None

    def add(cls, part):
        if out and out[-1][0] == cls == "":
            out[-1][1] += part
        else:
            out.append([cls, part])

    for match in lexer.finditer(text):
        if match.start() > at:
            add("", text[at:match.start()])
        cls = match.lastgroup
        if cls == "name":
            cls = defining or words.get(match.group(), "")
            defining = _DEFINES.get(match.group())
        add(cls, match.group())
        at = match.end()
    if at < len(text):
        add("", text[at:])
    return out


def of(data: dict) -> dict:
    """The pieces of each program in a widget's data, as the data holds them: {"code": {language:
    {lang: pieces}}} and, for the conventions' programs, {"snippets": {library: {lang: pieces}}}."""
    found = {}
    if "code" in data:
        found["code"] = {key: {lang: pieces(text, key) for lang, text in texts.items()}
                         for key, texts in data["code"].items()}
    if "snippets" in data:
        found["snippets"] = {key: {lang: pieces(text, LANGUAGE[key]) for lang, text in texts.items()}
                             for key, texts in data["snippets"].items()}
    return found
