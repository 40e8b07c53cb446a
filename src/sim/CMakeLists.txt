mba_add_module(NAME sim DEPENDS geometry nav LIBS fmt::fmt)
