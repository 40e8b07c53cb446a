mba_add_module(NAME planner DEPENDS pddl io LIBS fmt::fmt)
