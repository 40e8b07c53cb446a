mba_add_module(NAME reactive DEPENDS planner pddl LIBS fmt::fmt)
