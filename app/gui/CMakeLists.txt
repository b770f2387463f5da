# rotlab-gui: see ui/. (filled in by the GUI work)
