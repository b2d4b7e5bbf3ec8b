#!/usr/bin/python3
"""Build step of the flight report: one HTML template with three.js, uPlot and the page's own
scripts inlined (the page must work offline, from a file), and the same text as a C++ source
so that dronecourse-sitl and dronecourse-report carry it inside the executable.

usage: inline_page.py NODE_MODULES PAGE_DIR OUT.html OUT.cpp

three.js ships as two ES modules (three.module.js imports three.core.js); an inline module
script cannot import another inline one, so both are turned into one classic script here:
each module's body runs in its own function, its closing `export { ... }` becomes the object
it returns, and the module's `import { ... } from './three.core.js'` a destructuring of the
core's. The rewrite is checked: any other import or export statement fails the build.
"""
import os
import re
import sys

# The page's scripts, in order: later files use what earlier ones define.
PAGE_SCRIPTS = ["common.js", "orbit.js", "scene.js", "phases.js", "plots.js", "summary.js",
                "flight.js", "histogram.js", "campaign.js", "main.js"]
DATA_MARK = "@DC_DATA@"
DELIM = "dcpage"  # the raw string literals' delimiter: )dcpage" must not occur in the page


def fail(message):
    sys.exit("inline_page: " + message)


def read(path):
    with open(path, encoding="utf-8") as f:
        return f.read()


def module_to_function(source, name):
    """The body of an ES module as a function expression returning its exports."""
    lines = source.split("\n")
    body, exports, imports = [], None, []
    for line in lines:
        if line.startswith("import "):
            m = re.fullmatch(r"import \{([^}]*)\} from '\./three\.core\.js';", line)
            if not m:
                fail(f"{name}: unexpected import: {line[:80]}")
            imports.append(m.group(1))
        elif line.startswith("export "):
            if re.fullmatch(r"export \{[^}]*\} from '\./three\.core\.js';", line):
                continue  # a re-export of the core: the core's object is merged in anyway
            m = re.fullmatch(r"export \{([^}]*)\};", line)
            if not m or exports is not None:
                fail(f"{name}: unexpected export: {line[:80]}")
            exports = m.group(1)
        else:
            body.append(line)
    if exports is None:
        fail(f"{name}: no export statement")
    if " as " in exports or any(" as " in i for i in imports):
        fail(f"{name}: renamed imports or exports are not handled")
    head = "".join(f"const {{{i}}} = __threeCore;\n" for i in imports)
    return "(function () {\n'use strict';\n" + head + "\n".join(body) + f"\nreturn {{{exports}}};\n}})()"


def strip_doc_comments(source, name):
    """Drops the block comments that stand on lines of their own (three's JSDoc: 40 % of its
    bytes), keeping the licence. Only whole lines go, and only where a comment opens at the
    start of a line and closes at the end of one; any other "*/" inside fails the build rather
    than risk cutting code."""
    out, block = [], None
    for line in source.split("\n"):
        s = line.strip()
        opens_alone = s.startswith("/*") and ("*/" not in s[2:] or (s.endswith("*/") and s.count("*/") == 1))
        if block is None and opens_alone:
            block = []
        if block is None:  # code, or code after a short comment (/*@__PURE__*/ new ...)
            out.append(line)
            continue
        block.append(line)
        closes = s.endswith("*/") and (len(block) > 1 or len(s) >= 4)
        if "*/" in s and not closes or s.count("*/") > 1:
            fail(f"{name}: a comment closes mid-line: {s[:80]}")
        if closes:
            if any("@license" in b for b in block):
                out.extend(block)
            block = None
    if block is not None:
        fail(f"{name}: a comment never closes")
    return "\n".join(out)


def three_script(node_modules):
    build = os.path.join(node_modules, "three", "build")
    core = module_to_function(strip_doc_comments(read(os.path.join(build, "three.core.js")), "three.core.js"), "three.core.js")
    renderer = module_to_function(strip_doc_comments(read(os.path.join(build, "three.module.js")), "three.module.js"),
                                  "three.module.js")
    return ("var THREE = (function () {\nconst __threeCore = " + core + ";\n" +
            "return Object.assign({}, __threeCore, " + renderer + ");\n})();\n")


def check_inlinable(text, name):
    # Inside <script>, "</script" ends the element and "<!--" changes how the parser reads on.
    for bad in ("</script", "<!--"):
        if bad in text.lower():
            fail(f"{name} contains {bad!r} and cannot be inlined in a <script>")


def build_page(node_modules, page_dir):
    parts = {
        "THREE": three_script(node_modules),
        "UPLOT": read(os.path.join(node_modules, "uplot", "dist", "uPlot.iife.min.js")),
        "UPLOT_CSS": read(os.path.join(node_modules, "uplot", "dist", "uPlot.min.css")),
        "PAGE_CSS": read(os.path.join(page_dir, "report.css")),
        "PAGE_JS": "\n".join(read(os.path.join(page_dir, f)) for f in PAGE_SCRIPTS),
    }
    for key, text in parts.items():
        check_inlinable(text, key)
        if DATA_MARK in text:
            fail(f"{key} contains the data mark {DATA_MARK}")
    page = read(os.path.join(page_dir, "report.html"))
    for key, text in parts.items():
        mark = f"/*@{key}@*/"
        if page.count(mark) != 1:
            fail(f"report.html must hold {mark} once")
        page = page.replace(mark, text)
    if page.count(DATA_MARK) != 1:
        fail(f"the page must hold {DATA_MARK} once")
    return page


def chunks(text, size=30000):
    """Pieces of at most about `size` bytes, cut before an ASCII byte (never inside a UTF-8
    sequence), each within the length a C++ compiler must accept for one string literal."""
    data = text.encode("utf-8")
    start = 0
    while start < len(data):
        end = min(start + size, len(data))
        while end < len(data) and data[end] >= 0x80:
            end -= 1
        yield data[start:end].decode("utf-8")
        start = end


def write_cpp(page, path):
    if f"){DELIM}\"" in page:
        fail(f"the page contains the raw-string delimiter ){DELIM}\"")
    pieces = list(chunks(page))
    with open(path, "w", encoding="utf-8") as f:
        f.write("// Generated by sim_host/report/inline_page.py: the report page's template.\n")
        f.write('#include "sim_host/report/page_template.hpp"\n\nnamespace report {\n\n')
        f.write("const char* const kPageChunks[] = {\n")
        for p in pieces:
            f.write(f'R"{DELIM}({p}){DELIM}",\n')
        f.write("};\n")
        f.write(f"const size_t kPageChunkCount = {len(pieces)};\n\n}}  // namespace report\n")


def main():
    if len(sys.argv) != 5:
        sys.exit(__doc__)
    node_modules, page_dir, out_html, out_cpp = sys.argv[1:]
    page = build_page(node_modules, page_dir)
    with open(out_html, "w", encoding="utf-8") as f:
        f.write(page)
    write_cpp(page, out_cpp)


if __name__ == "__main__":
    main()
