mba_add_module(NAME geometry LIBS fmt::fmt)
