# expect: :2:1: a condition file must be a mapping (draft_fwd: 12.1 m, ...) (got a sequence)
- draft_fwd: 12
