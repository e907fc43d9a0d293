- 1
- 2
# expect: line 1
