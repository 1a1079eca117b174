# (firmware-in-the-loop rig: below)
