mba_add_module(NAME pddl DEPENDS io LIBS fmt::fmt)
