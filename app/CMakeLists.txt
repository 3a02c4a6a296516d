# placeholder until the app library lands
