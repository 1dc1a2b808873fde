# expect: :2:1: a form file must be a mapping of sections (form, ship, turning, ...) (got a sequence)
- form: surveyor
