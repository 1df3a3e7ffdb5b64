"""Checks an orbita compare report.html: the tags balance (html.parser), there is no script, and
at least MIN_IMAGES images are embedded as PNG data URIs that decode to PNG files.
Usage: check_report.py report.html MIN_IMAGES. Prints what is wrong and exits 1, or prints 'ok'."""
import base64
import sys
from html.parser import HTMLParser

VOID = {"area", "base", "br", "col", "embed", "hr", "img", "input", "link", "meta", "source",
        "track", "wbr"}


class Checker(HTMLParser):
    def __init__(self):
        super().__init__()
        self.stack, self.errors, self.images, self.scripts = [], [], 0, 0

    def handle_starttag(self, tag, attrs):
        if tag == "script":
            self.scripts += 1
        if tag == "img":
            src = dict(attrs).get("src", "")
            prefix = "data:image/png;base64,"
            if not src.startswith(prefix):
                self.errors.append("image not embedded: " + src[:60])
            elif not base64.b64decode(src[len(prefix):]).startswith(b"\x89PNG\r\n\x1a\n"):
                self.errors.append("embedded image is not a PNG")
            else:
                self.images += 1
        if tag not in VOID:
            self.stack.append((tag, self.getpos()))

    def handle_endtag(self, tag):
        if tag in VOID:
            return
        if not self.stack or self.stack[-1][0] != tag:
            self.errors.append("unbalanced </%s> at line %d (open: %s)" %
                               (tag, self.getpos()[0], self.stack[-1] if self.stack else None))
            return
        self.stack.pop()


def main():
    path, min_images = sys.argv[1], int(sys.argv[2])
    c = Checker()
    with open(path, encoding="utf-8") as f:
        c.feed(f.read())
    c.close()
    errors = list(c.errors)
    if c.stack:
        errors.append("unclosed tags: %s" % c.stack)
    if c.scripts:
        errors.append("%d script elements" % c.scripts)
    if c.images < min_images:
        errors.append("%d embedded images, expected at least %d" % (c.images, min_images))
    if errors:
        print("\n".join(errors))
        sys.exit(1)
    print("ok: %d images" % c.images)


main()
