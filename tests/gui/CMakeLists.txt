# GUI tests (label gui)
