#!/usr/bin/env python3
"""The paper's Fig. 12 as an image: docs/img/render-arm-line.png.

Runs rover_sim on worlds/arm_line.world with its fixed camera "arm" (the rover stands still, the tool
runs a 0.3 m straight line; rover_sim draws the target line as an overlay while the arm_line task runs)
and puts the frame at the start of the line and the one at its end side by side (needs Pillow).

usage: scripts/render_arm_line.py [OUT.png]   (ROVER_SIM=path/to/rover_sim)
"""

import os
import subprocess
import sys
import tempfile

sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), "experiments"))
import common  # noqa: E402

FPS = 2
START_S, END_S = 4.5, 10.5  # s: just after the line starts (after arm_joints 3 s + settle 1 s), near its end


def main():
    from PIL import Image  # only this script needs it

    out = sys.argv[1] if len(sys.argv) > 1 else os.path.join(common.REPO, "docs", "img", "render-arm-line.png")
    with tempfile.TemporaryDirectory() as tmp:
        cmd = [common.rover_sim(), "--world", os.path.join(common.REPO, "worlds", "arm_line.world"), "--camera", "arm",
               "--frames", tmp, "--fps", str(FPS), "--width", "640", "--height", "480", "--quiet",
               "--summary", os.path.join(tmp, "summary.json")]
        print("+ " + " ".join(cmd))
        subprocess.run(cmd, check=True)
        frames = [Image.open(os.path.join(tmp, "frame_%06d.png" % round(t * FPS))).convert("RGB")
                  for t in (START_S, END_S)]
        w, h = frames[0].size
        composite = Image.new("RGB", (2 * w + 8, h), (255, 255, 255))
        for k, im in enumerate(frames):
            composite.paste(im, (k * (w + 8), 0))
        composite.save(out)
    print("wrote " + out)


if __name__ == "__main__":
    main()
