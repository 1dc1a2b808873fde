# edit.awk - a bad-input fixture (tests/bad*/NN-name.edit) made into the
# file it stands for: the current base file with the fixture's edits.
#
# usage: awk -f tests/edit.awk FIXTURE.edit >OUT.yaml
#
# A fixture is lines of `key: "text"` (lines starting with # are comments):
#
#   base: samples/abs-vlcc.yaml       the file to start from, relative to
#                                     the top of the repository ("none":
#                                     start from an empty file)
#   replace: "old"                    replace the first occurrence of the
#   with: "new"                       exact text old by new
#   delete: "old"                     remove the first occurrence of old
#   delete-from: "old"                remove the first occurrence of old and
#                                     everything after it
#   append: "new"                     add new at the end
#
# Texts are in double quotes, with \n for a line break, \t, \" and \\.
# The edits apply in order.  A text to replace or delete that is not in the
# file is an error (exit 2): a fixture whose base has moved on fails rather
# than silently testing nothing.
function fail(msg) {
	printf "edit.awk: %s:%d: %s\n", FILENAME, FNR, msg > "/dev/stderr"
	failed = 1
	exit 2
}
function unquote(s,    out, i, c, n) {
	if (s !~ /^".*"[ \t]*$/)
		fail("the text must be in double quotes")
	sub(/[ \t]*$/, "", s)
	s = substr(s, 2, length(s) - 2)
	out = ""
	n = length(s)
	for (i = 1; i <= n; i++) {
		c = substr(s, i, 1)
		if (c == "\\") {
			i++
			c = substr(s, i, 1)
			if (c == "n") c = "\n"
			else if (c == "t") c = "\t"
			else if (c != "\\" && c != "\"") fail("unknown escape \\" c)
		} else if (c == "\"") {
			fail("a \" inside the text must be written \\\"")
		}
		out = out c
	}
	return out
}
function value(line) {
	sub(/^[a-z-]+:[ \t]*/, "", line)
	return line
}
function need_base() {
	if (!have_base) fail("the first edit comes before base:")
}
function find(what,    at) {
	if (what == "") fail("an empty text to find")
	at = index(text, what)
	if (at == 0) fail("not in " base ": \"" what "\"")
	return at
}
BEGIN { have_base = 0; pending = ""; text = "" }
/^[ \t]*(#|$)/ { next }
/^base:/ {
	if (have_base) fail("a second base:")
	base = value($0)
	have_base = 1
	if (base != "none") {
		while ((r = (getline line < base)) > 0)
			text = text line "\n"
		if (r < 0) fail("cannot read " base)
		close(base)
	}
	next
}
/^replace:/ {
	need_base()
	if (pending != "") fail("replace: without its with:")
	pending = unquote(value($0))
	if (pending == "") fail("an empty text to replace")
	next
}
/^with:/ {
	if (pending == "") fail("with: without a replace: before it")
	at = find(pending)
	text = substr(text, 1, at - 1) unquote(value($0)) substr(text, at + length(pending))
	pending = ""
	edits++
	next
}
/^delete-from:/ {
	need_base()
	if (pending != "") fail("replace: without its with:")
	at = find(unquote(value($0)))
	text = substr(text, 1, at - 1)
	edits++
	next
}
/^delete:/ {
	need_base()
	if (pending != "") fail("replace: without its with:")
	what = unquote(value($0))
	at = find(what)
	text = substr(text, 1, at - 1) substr(text, at + length(what))
	edits++
	next
}
/^append:/ {
	need_base()
	if (pending != "") fail("replace: without its with:")
	text = text unquote(value($0))
	edits++
	next
}
{ fail("not a key of a fixture (base, replace, with, delete, delete-from, append): " $0) }
END {
	if (failed) exit 2
	if (!have_base) { FNR = 0; fail("no base:") }
	if (pending != "") fail("replace: without its with:")
	if (!edits) fail("no edit")
	printf "%s", text
}
