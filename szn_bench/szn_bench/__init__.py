"""Experiment harnesses: every number the README and docs/results.md quote is measured here.

- navigation: ``szn bench`` (:mod:`.bench_cmd`), one trial at the ROM level
  (:mod:`.episode`) or with the MuJoCo robot (:mod:`.mujoco_trial`), the tables and plots
  (:mod:`.summary`) and the safety metrics shared with ``szn launch`` (:mod:`.safety`);
- walking (:mod:`.walking`): ``szn walk-test`` and its envelope search, the graph walk,
  fall margins, the model-error GP fit (``szn train-gp``) and the walking plots;
- components: the tracker (:mod:`.tracker_bench`) and bag I/O (:mod:`.bag_bench`).

Harnesses measure and print; they drive the same cores the nodes run.
"""
