# placeholder until the coupling library lands
