# expect: :1:1: the file is empty: a form file needs form, trial_date, ship, turning, zigzag_10, zigzag_20, pullout and stopping
