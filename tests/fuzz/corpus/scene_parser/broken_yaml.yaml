name: [1, 2
start: {position: [.nan, 1e999, "3"]}
&a goal: *a
