mba_add_module(NAME pddl LIBS fmt::fmt)
