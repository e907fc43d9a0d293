# nothing here
# expect: empty
