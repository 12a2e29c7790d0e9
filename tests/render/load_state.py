"""Opens a run with the state file docs/paraview/fracdem.pvsm, as File > Load State >
"Search files under specified directory" does in the GUI, and saves the last frame:
  pvpython load_state.py STATE RUN PNG [W H]
The camera is reset to the run (the state's camera is that of the run it was saved from)."""
import sys

from paraview.simple import (FindSource, GetActiveView, GetAnimationScene, LoadState, Render,
                             ResetCamera, SaveScreenshot)

state, run, png = sys.argv[1:4]
size = [int(sys.argv[4]), int(sys.argv[5])] if len(sys.argv) > 5 else [900, 300]
LoadState(state, data_directory=run, restrict_to_data_directory=True)
reader = FindSource("scene.pvd")
print("load_state: the reader opens %s" % reader.FileName)
scene = GetAnimationScene()
scene.UpdateAnimationUsingDataTimeSteps()
scene.AnimationTime = reader.TimestepValues[-1] if hasattr(reader.TimestepValues, "__len__") else reader.TimestepValues
view = GetActiveView()
view.ViewSize = size
ResetCamera(view)
Render(view)
SaveScreenshot(png, view, ImageResolution=size)
print("load_state: wrote %s" % png)
