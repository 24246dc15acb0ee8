#!/usr/bin/python3
"""Every relative link in the Markdown files under DIR names a file or folder that exists there,
so the docs read whole wherever they are: the source tree, or the installed share/doc/suiboku.
Links with a scheme (https:, mailto:) and in-page anchors are not followed; fenced code is
skipped. Prints each broken link as FILE -> TARGET and exits 1 if there is one.

    check_doc_links.py DIR
"""
import os
import re
import sys

LINK = re.compile(r"\]\(([^)\s]+)(?:\s+\"[^\"]*\")?\)")
FENCE = re.compile(r"```.*?```", re.S)


def broken_links(root):
    for folder, dirs, files in os.walk(root):
        dirs[:] = [d for d in dirs if not d.startswith(".") and d != "build"]
        for name in sorted(files):
            if not name.endswith(".md"):
                continue
            path = os.path.join(folder, name)
            with open(path, encoding="utf-8") as f:
                text = FENCE.sub("", f.read())
            for m in LINK.finditer(text):
                target = m.group(1)
                if re.match(r"[a-z][a-z0-9+.-]*:", target) or target.startswith("#"):
                    continue
                if not os.path.exists(os.path.join(folder, target.split("#")[0])):
                    yield path, target


def main():
    root = sys.argv[1]
    count = 0
    files = 0
    for path, target in broken_links(root):
        print("%s -> %s" % (os.path.relpath(path, root), target))
        count += 1
    for _, _, names in os.walk(root):
        files += sum(n.endswith(".md") for n in names)
    if files == 0:
        print("check_doc_links: no Markdown files under %s" % root)
        return 1
    print("check_doc_links: %d broken links in %d Markdown files under %s" % (count, files, root))
    return 1 if count else 0


if __name__ == "__main__":
    sys.exit(main())
