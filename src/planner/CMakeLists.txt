mba_add_module(NAME planner DEPENDS pddl LIBS fmt::fmt)
