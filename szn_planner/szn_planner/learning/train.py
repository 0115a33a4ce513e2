"""Training of PPN and ESN (paper Sec. VI): L = a1 L_KL + a2 L_Z + a3 L_STL, Adam, plus
the z = 0 prediction's displacement error (weight ``z0_weight``, see TrainConfig).

Checkpoints are selected on the validation split (z = 0 ADE of the midpoints), never on
test. Deterministic for a given seed, data and thread count.
"""
from __future__ import annotations

import time
from dataclasses import asdict, dataclass, field

import numpy as np
import torch
from tqdm import tqdm

from ..data.eth_ucy import SampleSet
from ..networks import szn
from ..networks.backends import TORCH
from ..networks.weights import init_params
from .losses import ZonotopeLossConfig, decode, kl_divergence, midpoints, stl_losses, \
    zonotope_losses
from .evaluate import ppn_summaries
from .tensors import esn_arrays, ppn_arrays


@dataclass
class TrainConfig:
    """Everything that determines a training run; written into the weight card."""

    model: str                       # 'ppn' or 'esn'
    heldout: str = 'univ'
    stl: bool = True                 # ESN only: add the STL locomotion losses
    epochs: int = 60
    batch_size: int = 128
    lr: float = 3e-3
    lr_final: float = 1e-4           # cosine decay from lr to lr_final over the epochs
    seed: int = 0
    alpha: tuple[float, float, float] = (1.0, 100.0, 1.0)   # KL, L_Z, L_STL
    endpoint_weight: float = 1.0     # PPN: PECNet's endpoint reconstruction loss
    rotate: bool = True              # augment: rotate each training sample by a random angle
    neighbours: bool = True          # ESN only: False trains on a masked neighbour input
    nbr_input: str = 'mean'          # ESN only: E_future's input kind (szn.NBR_INPUTS)
    linear_skip: bool = False        # residual on a learned linear extrapolation (szn.py)
    # epochs over which the KL weight ramps linearly from 0 to alpha[0] (0: none); a PPN
    # started at constant velocity (linear_skip) otherwise collapsed its posterior: z had
    # no effect, best-of-20 = z = 0
    kl_warmup: int = 0
    # start from these weights (a file of the same model) and train only a linear skip
    # added at zero (PPN's P_cv, ESN's S_cv): the rest, latent included, stays as it was
    finetune: str = ''
    # ESN only: the neighbours' futures it is trained on, 'ground_truth' or 'ppn' (PPN's
    # z = 0 prediction, what the planner gives it online)
    neighbour_futures: str = 'ground_truth'
    # weight of the z = 0 prediction's ADE (and PPN's endpoint error) next to the posterior
    # sample's, the prediction the planner uses: ESN validation ADE 0.201 -> 0.167 m but
    # UNIV test 0.220 -> 0.256 m (README); PPN's did not change (0.2655 -> 0.2644 m)
    z0_weight: float = 0.0
    zonotope: ZonotopeLossConfig = field(default_factory=ZonotopeLossConfig)

    def as_dict(self) -> dict:
        return asdict(self)


class SZNModule(torch.nn.Module):
    """The parameters of one network as torch Parameters, keyed like the weight file."""

    def __init__(self, params: dict[str, np.ndarray]):
        super().__init__()
        self._names = list(params)
        self.store = torch.nn.ParameterDict({
            n.replace('.', '__'): torch.nn.Parameter(torch.tensor(v, dtype=torch.float64))
            for n, v in params.items()})

    def params(self) -> dict[str, torch.Tensor]:
        return {n: self.store[n.replace('.', '__')] for n in self._names}

    def numpy(self) -> dict[str, np.ndarray]:
        return {n: p.detach().numpy().copy() for n, p in self.params().items()}


def _t(x: np.ndarray) -> torch.Tensor:
    return torch.as_tensor(np.ascontiguousarray(x), dtype=torch.float64)


def prepare(cfg: TrainConfig, samples: SampleSet, ppn_params=None) -> dict[str, torch.Tensor]:
    """The network inputs and targets of a split, as float64 tensors; ``ppn_params``:
    the PPN whose predictions are the ESN's neighbour futures ('ppn')."""
    if cfg.model == 'ppn':
        a = ppn_arrays(samples)
        return {'past': _t(a.past), 'ego_next': _t(a.ego_next), 'future': _t(a.future),
                'endpoint_offset': _t(a.endpoint_offset)}
    a = esn_arrays(samples, esn_neighbour_futures(cfg, samples, ppn_params),
                   neighbours=cfg.neighbours, kind=cfg.nbr_input)
    return {'nbr': _t(a.nbr), 'goal': _t(a.goal), 'ego_next': _t(a.ego_next),
            'future': _t(a.future)}


def esn_neighbour_futures(cfg: TrainConfig, samples: SampleSet, ppn_params=None):
    """The (P, 16) neighbour future summaries ESN trains on; None: the ground truth."""
    if cfg.neighbour_futures == 'ground_truth':
        return None
    if cfg.neighbour_futures != 'ppn' or ppn_params is None:
        raise ValueError("neighbour_futures 'ppn' needs PPN weights; or use 'ground_truth'")
    return ppn_summaries(ppn_params, samples)


def rotate_batch(batch: dict[str, torch.Tensor], generator: torch.Generator):
    """Rotate every 2-D quantity of each sample by one random angle about the ego.

    All inputs are ego-relative world-axis vectors, so a rotated sample is as valid as
    the original; the scenes' fixed walking directions no longer leak into the nets.
    """
    first = next(iter(batch.values()))
    angle = torch.rand(len(first), generator=generator, dtype=torch.float64) * 2 * torch.pi
    cos, sin = torch.cos(angle), torch.sin(angle)
    rot = torch.stack([torch.stack([cos, -sin], -1), torch.stack([sin, cos], -1)], -2)

    def apply(x):
        pts = x.reshape(len(x), -1, 2)
        return (pts @ rot.transpose(-1, -2)).reshape(x.shape)
    return {k: apply(v) for k, v in batch.items()}


def decode_rows(cfg: TrainConfig, p, batch, z):
    """Decode latent ``z`` for every row: (out70, endpoint or None)."""
    if cfg.model == 'ppn':
        endpoint, out = szn.ppn_decode(p, TORCH, batch['past'], batch['ego_next'], z)
        return out, endpoint
    return szn.esn_decode(p, TORCH, batch['nbr'], batch['goal'], batch['ego_next'], z), None


def forward_train(cfg: TrainConfig, p, batch, generator: torch.Generator):
    """Posterior sample, decode; returns (out70, endpoint or None, mu, logvar)."""
    if cfg.model == 'ppn':
        mu, logvar = szn.ppn_encode(p, TORCH, batch['past'], batch['ego_next'],
                                    batch['endpoint_offset'])
    else:
        mu, logvar = szn.esn_encode(p, TORCH, batch['nbr'], batch['goal'],
                                    batch['ego_next'], batch['future'].flatten(-2))
    eps = torch.randn(mu.shape, generator=generator, dtype=mu.dtype)
    out, endpoint = decode_rows(cfg, p, batch, mu + torch.exp(0.5 * logvar) * eps)
    return out, endpoint, mu, logvar


def predict_mean(cfg: TrainConfig, p, data) -> torch.Tensor:
    """z = 0 prediction (70 outputs) for every row of ``data``."""
    with torch.no_grad():
        z = torch.zeros(len(data['future']), szn.N_Z, dtype=torch.float64)
        return decode_rows(cfg, p, data, z)[0]


def loss_terms(cfg: TrainConfig, p, batch, generator) -> dict[str, torch.Tensor]:
    """Every weighted term of the loss for one batch; their sum is minimised."""
    out, endpoint, mu, logvar = forward_train(cfg, p, batch, generator)
    a_kl, a_z, a_stl = cfg.alpha
    terms = {k: a_z * v for k, v in zonotope_losses(out, batch['future'], cfg.zonotope).items()}
    terms['kl'] = a_kl * kl_divergence(mu, logvar)
    if endpoint is not None:
        terms['endpoint'] = cfg.endpoint_weight * a_z * \
            (endpoint - batch['future'][:, -1]).norm(dim=-1).mean()
    if cfg.model == 'esn' and cfg.stl:
        terms.update({k: a_stl * v for k, v in stl_losses(out).items()})
    if cfg.z0_weight > 0:
        out0, end0 = decode_rows(cfg, p, batch, torch.zeros_like(mu))
        err = (decode(out0)[0] - midpoints(batch['future'])).norm(dim=-1)
        terms['z0_ade'] = cfg.z0_weight * a_z * err.mean()
        if end0 is not None:
            terms['z0_endpoint'] = cfg.z0_weight * cfg.endpoint_weight * a_z * \
                (end0 - batch['future'][:, -1]).norm(dim=-1).mean()
    return terms


def val_ade(cfg: TrainConfig, p, data) -> float:
    centers, _ = decode(predict_mean(cfg, p, data))
    return float((centers - midpoints(data['future'])).norm(dim=-1).mean())


SKIP_BLOCKS = ('P_cv', 'S_cv')


def initial_params(cfg: TrainConfig) -> dict[str, np.ndarray]:
    """Random (seeded) parameters, or with ``finetune`` the named file's plus a linear
    skip at zero (its outputs, and so its predictions, unchanged at the start)."""
    if not cfg.finetune:
        return init_params(cfg.model, cfg.seed, cfg.nbr_input, cfg.linear_skip)
    from ..networks.weights import load_weights
    model, params, _ = load_weights(cfg.finetune)
    if model != cfg.model:
        raise ValueError(f'{cfg.finetune} holds {model!r} weights, not {cfg.model!r}')
    skip = init_params(cfg.model, 0, szn.nbr_input_of(params) if model == 'esn' else 'mean',
                       linear_skip=True)
    for name in skip:
        if name.split('.')[0] in SKIP_BLOCKS and name not in params:
            params[name] = np.zeros_like(skip[name])
    return params


def train(cfg: TrainConfig, train_set: SampleSet, val_set: SampleSet,
          progress: bool = True, ppn_params=None) -> tuple[dict[str, np.ndarray], dict]:
    """Train one network; returns (best parameters by validation ADE, metrics).
    ``ppn_params``: ESN with neighbour_futures 'ppn'."""
    torch.manual_seed(cfg.seed)
    generator = torch.Generator().manual_seed(cfg.seed)
    module = SZNModule(initial_params(cfg))
    if cfg.finetune:
        for name, p in module.params().items():
            p.requires_grad_(name.split('.')[0] in SKIP_BLOCKS)
    optimiser = torch.optim.Adam([p for p in module.parameters() if p.requires_grad],
                                 lr=cfg.lr)
    schedule = torch.optim.lr_scheduler.CosineAnnealingLR(optimiser, T_max=max(cfg.epochs, 1),
                                                          eta_min=cfg.lr_final)
    data, val = prepare(cfg, train_set, ppn_params), prepare(cfg, val_set, ppn_params)
    n = len(data['future'])
    best = (float('inf'), module.numpy(), -1)
    history = []
    start = time.monotonic()
    bar = tqdm(range(cfg.epochs), desc=f'train {cfg.model}', unit='epoch', disable=not progress)
    for epoch in bar:
        order = torch.randperm(n, generator=generator)
        sums: dict[str, float] = {}
        for i in range(0, n, cfg.batch_size):
            idx = order[i:i + cfg.batch_size]
            batch = {k: v[idx] for k, v in data.items()}
            if cfg.rotate:
                batch = rotate_batch(batch, generator)
            terms = loss_terms(cfg, module.params(), batch, generator)
            if cfg.kl_warmup > 0:
                terms['kl'] = terms['kl'] * min(1.0, (epoch + 1) / cfg.kl_warmup)
            loss = sum(terms.values())
            optimiser.zero_grad()
            loss.backward()
            optimiser.step()
            for k, v in terms.items():
                sums[k] = sums.get(k, 0.0) + float(v.detach()) * len(idx) / n
        schedule.step()
        ade = val_ade(cfg, module.params(), val)
        history.append({'epoch': epoch, 'val_ade': ade, **sums})
        if ade < best[0]:
            best = (ade, module.numpy(), epoch)
        bar.set_postfix(val_ade=f'{ade:.3f}', best=f'{best[0]:.3f}')
    metrics = {'val_ade_z0': best[0], 'best_epoch': best[2], 'epochs': cfg.epochs,
               'train_rows': n, 'val_rows': len(val['future']),
               'wall_time_s': time.monotonic() - start, 'history': history}
    return best[1], metrics
