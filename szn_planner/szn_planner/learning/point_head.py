"""Training of PPN's point head (P_point, :func:`szn_planner.networks.szn.ppn_point`).

The CVAE's z = 0 decode is the mean of a latent model trained for best-of-N; on UNIV it
was worse than constant velocity (test ADE 0.304 against 0.2935 m). The point head is a
deterministic MLP on the same inputs, a residual on constant velocity, trained on the
displacement error of its 7 centers and endpoint alone. It is trained after the CVAE
and apart from it (its own seed and generator, only its own weights), so the CVAE and
its samples stay exactly as trained; the head can also be added to a trained PPN file
(``szn train --model ppn --point-head --cvae FILE``).
"""
from __future__ import annotations

import time
from dataclasses import asdict, dataclass

import numpy as np
import torch
from tqdm import tqdm

from ..data.eth_ucy import SampleSet
from ..networks import szn
from ..networks.backends import TORCH
from ..networks.weights import init_params
from .tensors import midpoints, ppn_arrays


@dataclass
class PointHeadConfig:
    """Everything that determines a point-head run; written into the weight card."""

    epochs: int = 40
    batch_size: int = 256
    lr: float = 1e-3
    lr_final: float = 1e-5
    seed: int = 0
    rotate: bool = True          # the CVAE's augmentation: a random rotation about the ego

    def as_dict(self) -> dict:
        return asdict(self)


def _targets(samples: SampleSet) -> dict[str, torch.Tensor]:
    a = ppn_arrays(samples)
    points = np.concatenate([midpoints(a.future), a.future[:, -1:]], axis=1)   # (P, 8, 2)
    return {k: torch.as_tensor(np.ascontiguousarray(v), dtype=torch.float64)
            for k, v in (('past', a.past), ('ego_next', a.ego_next),
                         ('points', points.reshape(-1, 16)))}


def point_errors(params, batch: dict[str, torch.Tensor]) -> torch.Tensor:
    """(P, 8) distances of the head's 7 centers and endpoint from the ground truth."""
    current = batch['past'][:, 14:16].repeat(1, 8)
    pred = szn.ppn_point(params, TORCH, batch['past'], batch['ego_next']) + current
    return (pred - batch['points']).reshape(-1, 8, 2).norm(dim=-1)


def train_point_head(cfg: PointHeadConfig, ppn: dict[str, np.ndarray], train_set: SampleSet,
                     val_set: SampleSet, progress: bool = True
                     ) -> tuple[dict[str, np.ndarray], dict]:
    """``ppn`` with a trained P_point block (the rest copied unchanged) and the metrics
    of the checkpoint with the lowest validation ADE of the centers."""
    from .train import SZNModule, rotate_batch
    head = {k: v for k, v in init_params('ppn', cfg.seed, point_head=True).items()
            if k.startswith('P_point.')}
    last = len(szn.POINT_HEAD) - 2
    head[f'P_point.{last}.W'][:] = 0.0        # start at constant velocity
    head[f'P_point.{last}.b'][:] = 0.0
    module = SZNModule(head)
    generator = torch.Generator().manual_seed(cfg.seed)
    optimiser = torch.optim.Adam(module.parameters(), lr=cfg.lr)
    schedule = torch.optim.lr_scheduler.CosineAnnealingLR(optimiser, T_max=max(cfg.epochs, 1),
                                                          eta_min=cfg.lr_final)
    data, val = _targets(train_set), _targets(val_set)
    n = len(data['past'])
    best = (float('inf'), module.numpy(), -1)
    history = []
    start = time.monotonic()
    bar = tqdm(range(cfg.epochs), desc='train ppn point head', unit='epoch',
               disable=not progress)
    for epoch in bar:
        order = torch.randperm(n, generator=generator)
        total = 0.0
        for i in range(0, n, cfg.batch_size):
            idx = order[i:i + cfg.batch_size]
            batch = {k: v[idx] for k, v in data.items()}
            if cfg.rotate:
                batch = rotate_batch(batch, generator)
            loss = point_errors(module.params(), batch).mean()
            optimiser.zero_grad()
            loss.backward()
            optimiser.step()
            total += float(loss.detach()) * len(idx) / n
        schedule.step()
        with torch.no_grad():
            ade = float(point_errors(module.params(), val)[:, :szn.N_ZONO].mean())
        history.append({'epoch': epoch, 'train_error': total, 'val_ade': ade})
        if ade < best[0]:
            best = (ade, module.numpy(), epoch)
        bar.set_postfix(val_ade=f'{ade:.3f}', best=f'{best[0]:.3f}')
    params = {k: v.copy() for k, v in ppn.items() if not k.startswith('P_point.')}
    params.update(best[1])
    metrics = {'config': cfg.as_dict(), 'val_ade': best[0], 'best_epoch': best[2],
               'train_rows': n, 'val_rows': len(val['past']),
               'wall_time_s': time.monotonic() - start, 'history': history}
    return params, metrics
