# bad: nothing but this comment
