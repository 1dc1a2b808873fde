# expect: :1:1: the file is empty: a template needs template, paper, columns, rows and parts
