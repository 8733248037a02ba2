# bad: a sequence where the scene's map belongs
- name
- start
