# The wheelhouse poster, portrait: the same nine parts as poster.yaml in
# two columns, for a bulkhead that is taller than it is wide.
#
# This template inherits from poster.yaml (the file beside it): the paper,
# margin, gap, type size, and every part's title and labels are those of
# poster.yaml, so a translation of poster.yaml is a translation of this
# poster too.  Here are only what differs: the orientation, the grid of
# columns and rows (relative sizes), and each part's cell [column, row]
# (from 0, top left) and span [columns, rows].  A part is named by its
# block, and a stopping part by its condition as well; a part left out
# here would keep its cell and span from poster.yaml.  To word one thing
# differently on this poster only, give it under the part, e.g.
#
#   - block: anchors
#     cell: [0, 5]
#     title: "Part 4  Anchors"
#     labels:
#       heaving_rate: "Heaving rate, per shackle"
#
# (one label replaces only that label), or give top-level `labels:` to
# replace a label in every part that prints it.

template: poster
inherit: poster.yaml
orientation: portrait
columns: [1.0, 1.0]
rows: [128, 462, 246, 247, 232, 130, 136]

parts:
  - block: title
    cell: [0, 0]
    span: [2, 1]

  - block: drafts_propulsion
    cell: [0, 1]
    span: [1, 1]

  - block: particulars
    cell: [1, 1]
    span: [1, 1]

  - block: anchors
    cell: [1, 5]
    span: [1, 1]

  - block: man_overboard
    cell: [1, 4]
    span: [1, 1]

  - block: turning
    cell: [0, 2]
    span: [2, 1]

  - block: stopping
    condition: loaded
    cell: [0, 3]
    span: [1, 1]

  - block: stopping_table
    cell: [0, 4]
    span: [1, 2]

  - block: stopping
    condition: ballast
    cell: [1, 3]
    span: [1, 1]

  - block: visibility
    cell: [0, 6]
    span: [2, 1]
