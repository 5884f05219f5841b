#!/usr/bin/python3
"""An idiomatic PyTorch MADDPG update (Lowe et al. 2017), for comparison with
`skyweave bench maddpg-update` (README "Performance" -> "The MADDPG update").

Written the way a typical research codebase writes it: nn.Sequential MLPs, deep-copied targets,
one torch.optim.Adam per network, autograd for every gradient. One update is, for every agent i,
one critic TD step (y = r_i + gamma (1 - done) Q'_i(o', a'), a'_j = pi'_j(o'_j), MSE loss) and one
actor step (agent i's replayed action replaced by pi_i(o_i), loss -mean Q_i), then the soft
updates of all targets (tau 0.01, in place). Like skyweave's bench it times updates on one fixed
batch of random transitions, and the target actions are computed once per update and shared by
the N critics, as skyweave does (so both do the same arithmetic; see `update_flops`).

Benchmark-only dependency, not in scripts/bootstrap.sh:
    apt install python3-torch
    /usr/bin/python3 bench/torch_maddpg.py --agents 3 --obs-dim 13 --hidden 64 --batch 256 \
        --threads 1 --updates 2000
Prints one JSON line. GFLOP/s uses skyweave's count (Maddpg::update_flops), not PyTorch's work.
"""
import argparse
import copy
import json
import os
import sys
import time


def mlp_forward_macs(sizes, batch):
    # MlpT::forward_macs: every layer's weight matrix times the batch.
    return sum(sizes[l + 1] * sizes[l] * batch for l in range(len(sizes) - 1))


def mlp_backward_macs(sizes, batch, with_param_grads, input_rows):
    # MlpT::backward_macs: weight gradients (if asked), the gradient into every layer but the
    # first, and the gradient into `input_rows` rows of the input.
    macs = 0
    for l in range(len(sizes) - 1):
        weights = sizes[l + 1] * sizes[l]
        if with_param_grads:
            macs += weights * batch
        if l > 0:
            macs += weights * batch
    return macs + sizes[1] * input_rows * batch


def update_flops(agents, obs_dim, act_dim, hidden, batch):
    """Maddpg::update_flops (common/learn/maddpg.cc): 2 x the multiply-adds of every matrix
    product in one update's forward and backward passes (bias adds, activations not counted)."""
    actor = [obs_dim, hidden, hidden, act_dim]
    critic = [agents * (obs_dim + act_dim), hidden, hidden, 1]
    b = batch
    target_actors = agents * mlp_forward_macs(actor, b)
    per_agent = (mlp_forward_macs(critic, b)                       # Q'_i
                 + mlp_forward_macs(critic, b)                     # TD forward
                 + mlp_backward_macs(critic, b, True, 0)           # dL/dw_i
                 + mlp_forward_macs(actor, b)                      # pi_i(o_i)
                 + mlp_forward_macs(critic, b)                     # Q_i(o, pi)
                 + mlp_backward_macs(critic, b, False, act_dim)    # dQ/da_i
                 + mlp_backward_macs(actor, b, True, 0))           # dJ/dtheta_i
    return 2.0 * (target_actors + agents * per_agent)


def parse_args():
    p = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    p.add_argument("--agents", type=int, default=3)
    p.add_argument("--obs-dim", type=int, default=13)
    p.add_argument("--act-dim", type=int, default=2)
    p.add_argument("--hidden", type=int, default=64)
    p.add_argument("--batch", type=int, default=256)
    p.add_argument("--threads", type=int, default=1)
    p.add_argument("--updates", type=int, default=1000)
    p.add_argument("--warmup", type=int, default=50, help="untimed updates first")
    p.add_argument("--seed", type=int, default=2026)
    return p.parse_args()


args = parse_args()
# Before torch loads. Debian's torch calls sgemm through the libblas.so.3 alternative: the
# reference BLAS unless an OpenBLAS is installed. A pthread OpenBLAS takes its thread count from
# the environment, not from torch.set_num_threads, and its threads next to torch's own OpenMP
# threads oversubscribe the cores (N = 3, hidden 64, --threads 2: 80 updates/s with 2 OpenBLAS
# threads, 256 with 1), so GEMMs stay on one thread unless OPENBLAS_NUM_THREADS says otherwise.
os.environ.setdefault("OMP_NUM_THREADS", str(args.threads))
os.environ.setdefault("OPENBLAS_NUM_THREADS", "1")

import torch  # noqa: E402
import torch.nn as nn  # noqa: E402
import torch.nn.functional as F  # noqa: E402

torch.set_num_threads(args.threads)
torch.set_num_interop_threads(1)
torch.manual_seed(args.seed)

GAMMA, TAU, ACTOR_LR, CRITIC_LR = 0.95, 0.01, 1e-3, 1e-4


def make_actor(obs_dim, act_dim, hidden):
    return nn.Sequential(nn.Linear(obs_dim, hidden), nn.ReLU(),
                         nn.Linear(hidden, hidden), nn.ReLU(),
                         nn.Linear(hidden, act_dim), nn.Tanh())


def make_critic(in_dim, hidden):
    return nn.Sequential(nn.Linear(in_dim, hidden), nn.ReLU(),
                         nn.Linear(hidden, hidden), nn.ReLU(),
                         nn.Linear(hidden, 1))


class Agent:
    def __init__(self, n, obs_dim, act_dim, hidden):
        self.actor = make_actor(obs_dim, act_dim, hidden)
        self.critic = make_critic(n * (obs_dim + act_dim), hidden)
        self.target_actor = copy.deepcopy(self.actor)
        self.target_critic = copy.deepcopy(self.critic)
        for p in list(self.target_actor.parameters()) + list(self.target_critic.parameters()):
            p.requires_grad_(False)
        self.actor_opt = torch.optim.Adam(self.actor.parameters(), lr=ACTOR_LR)
        self.critic_opt = torch.optim.Adam(self.critic.parameters(), lr=CRITIC_LR)


@torch.no_grad()
def soft_update(target, source, tau):
    for tp, p in zip(target.parameters(), source.parameters()):
        tp.mul_(1.0 - tau).add_(p, alpha=tau)


def maddpg_update(agents, obs, act, rew, next_obs, done):
    """obs, act, next_obs: lists of per-agent [B, dim] tensors; rew [B, N]; done [B, 1]."""
    n = len(agents)
    with torch.no_grad():
        target_act = [agents[j].target_actor(next_obs[j]) for j in range(n)]
        next_input = torch.cat(next_obs + target_act, dim=1)
    critic_input = torch.cat(obs + act, dim=1)
    for i, ag in enumerate(agents):
        # Critic TD step (eq. 17).
        with torch.no_grad():
            y = rew[:, i:i + 1] + GAMMA * (1.0 - done) * ag.target_critic(next_input)
        critic_loss = F.mse_loss(ag.critic(critic_input), y)
        ag.critic_opt.zero_grad()
        critic_loss.backward()
        ag.critic_opt.step()
        # Actor step (eq. 18) through the just-updated critic.
        policy_act = list(act)
        policy_act[i] = ag.actor(obs[i])
        actor_loss = -ag.critic(torch.cat(obs + policy_act, dim=1)).mean()
        ag.actor_opt.zero_grad()
        actor_loss.backward()
        ag.actor_opt.step()
    for ag in agents:
        soft_update(ag.target_actor, ag.actor, TAU)
        soft_update(ag.target_critic, ag.critic, TAU)


def main():
    n, od, ad, b = args.agents, args.obs_dim, args.act_dim, args.batch
    agents = [Agent(n, od, ad, args.hidden) for _ in range(n)]
    u = lambda *shape: torch.rand(*shape) * 2 - 1  # noqa: E731
    obs = [u(b, od) for _ in range(n)]
    act = [u(b, ad) for _ in range(n)]
    next_obs = [u(b, od) for _ in range(n)]
    rew = u(b, n)
    done = (torch.rand(b, 1) < 0.01).float()

    for _ in range(args.warmup):
        maddpg_update(agents, obs, act, rew, next_obs, done)
    t0 = time.perf_counter()
    for _ in range(args.updates):
        maddpg_update(agents, obs, act, rew, next_obs, done)
    s = time.perf_counter() - t0

    flops = update_flops(n, od, ad, args.hidden, b)
    print(json.dumps({
        "impl": "pytorch", "torch": torch.__version__, "agents": n, "obs_dim": od,
        "act_dim": ad, "hidden": args.hidden, "batch": b, "threads": args.threads,
        "updates": args.updates, "updates_per_s": args.updates / s,
        "ms_per_update": 1e3 * s / args.updates, "gflops": flops * args.updates / s / 1e9,
        "update_flops": flops}))
    sys.stdout.flush()


if __name__ == "__main__":
    main()
