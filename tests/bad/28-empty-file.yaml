# expect: :1:1: the file is empty: a vessel file needs the sections vessel, particulars, rudder, engine, engine_orders and conditions
# broken: nothing but comments (otherwise the sample abs-vlcc.yaml)
