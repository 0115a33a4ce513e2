"""Offscreen MuJoCo rendering of runs: `szn render BAG` and the bridge's ``record_video``.

- :mod:`szn_sim.render.run_data` turns a bag's decoded messages into arrays (the robot's
  qpos over time from odometry + joint states, the pedestrians with ids, the planner's
  overlays) and samples them at any instant; ROS-free (messages are duck-typed).
- :mod:`szn_sim.render.scene` draws one frame from such arrays with ``mujoco.Renderer``
  (EGL, headless): the robot model, pedestrians as capsules, ground overlays, a tracking
  and a top camera, text burned in; ROS-free.
- :mod:`szn_sim.render.video` writes frames to MP4 (H.264) or GIF with PyAV, and
  ``LiveRecorder`` films a running simulation (the bridge's hook).
- :mod:`szn_sim.render.cmd` is the `szn render` command.
"""
