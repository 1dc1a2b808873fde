# expect: :12:1: parts is required
# The wheelhouse poster, landscape: the arrangement of the ABS Guide's
# Appendix 7 Figure 1 (IMO A.601(15) Appendix 2).
#
# The page is a grid of columns and rows (relative sizes); each part names
# the block that fills it, its cell [column, row] (from 0, top left) and
# span [columns, rows], its title and every word it prints.  Translate or
# re-arrange freely: the blocks and the labels each needs are listed in
# README.md ("Poster templates").  Sizes scale with the paper: margin, gap
# and type are those of the paper named here.

template: poster
paper: A2
orientation: landscape
margin: 9 mm
gap: 3 mm
type_size: 8.5          # pt, the body text; titles and headings are larger
columns: [1.0, 1.12, 0.95]
rows: [0.62, 0.62, 1.78, 1.62, 1.78, 0.72]

