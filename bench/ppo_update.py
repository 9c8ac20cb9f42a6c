#!/usr/bin/python3
"""bench/ppo_update (Python side): the same PPO update as learning::Ppo::update in Debian's
python3-torch (same sizes, threads and BLAS): CleanRL's ppo_continuous_action update with the
running observation normaliser inside the model, KL-adaptive Adam per mini-batch, clipped value
loss, gradient-norm clipping. Prints seconds per update."""
import argparse
import math
import time

import torch
import torch.nn as nn


def mlp(i, hidden, o):
    layers, prev = [], i
    for h in hidden:
        layers += [nn.Linear(prev, h), nn.ELU()]
        prev = h
    layers.append(nn.Linear(prev, o))
    return nn.Sequential(*layers)


class ActorCritic(nn.Module):
    def __init__(self, obs, act, hidden, init_log_std):
        super().__init__()
        self.actor = mlp(obs, hidden, act)
        self.critic = mlp(obs, hidden, 1)
        with torch.no_grad():
            self.actor[-1].weight.mul_(0.01)
            self.actor[-1].bias.zero_()
        self.log_std = nn.Parameter(torch.full((act,), init_log_std))
        self.register_buffer("mean", torch.zeros(obs))
        self.register_buffer("var", torch.ones(obs))

    def norm(self, x):
        return torch.clamp((x - self.mean) / torch.sqrt(self.var + 1e-8), -5, 5)

    def get_action_and_value(self, obs, action=None):
        x = self.norm(obs)
        mean = self.actor(x)
        log_std = self.log_std.expand_as(mean)
        std = torch.exp(log_std)
        if action is None:
            action = (mean + std * torch.randn_like(mean)).detach()
        half = 0.5 * math.log(2 * math.pi)
        logp = (-(action - mean) ** 2 / (2 * std ** 2) - log_std - half).sum(-1)
        ent = (0.5 + half + log_std).sum(-1)
        return action, logp, ent, self.critic(x).squeeze(-1)


def gae(rew, val, dones, next_v, next_d, g=0.99, lam=0.95):
    T = rew.shape[0]
    adv = torch.zeros_like(rew)
    last = torch.zeros_like(next_v)
    for t in reversed(range(T)):
        nt = 1.0 - (next_d if t == T - 1 else dones[t + 1])
        nv = next_v if t == T - 1 else val[t + 1]
        delta = rew[t] + g * nv * nt - val[t]
        last = delta + g * lam * nt * last
        adv[t] = last
    return adv, adv + val


def main():
    p = argparse.ArgumentParser()
    for k, v in dict(obs=1360, act=72, steps=64, envs=64, epochs=5, threads=2, reps=1).items():
        p.add_argument("--" + k, type=int, default=v)
    p.add_argument("--hidden", default="1600,800,400,200", help="comma-separated layer sizes")
    p.add_argument("--trace", help="chrome trace of the timed updates (autograd profiler)")
    a = p.parse_args()
    torch.set_num_threads(a.threads)
    torch.manual_seed(1)
    m = ActorCritic(a.obs, a.act, [int(h) for h in a.hidden.split(",")], -0.5)
    opt = torch.optim.Adam(m.parameters(), lr=3e-4, eps=1e-5)
    T, N = a.steps, a.envs
    obs = torch.randn(T, N, a.obs)
    with torch.no_grad():
        acts, logps, vals = [], [], []
        for t in range(T):
            ac, lp, _, v = m.get_action_and_value(obs[t])
            acts.append(ac), logps.append(lp), vals.append(v)
    acts, logps, vals = torch.stack(acts), torch.stack(logps), torch.stack(vals)
    rew, dones = torch.randn(T, N), torch.zeros(T, N)
    best = 1e30
    lr = 3e-4
    prof = torch.autograd.profiler.profile() if a.trace else None
    if prof:
        prof.__enter__()
    for _ in range(a.reps):
        t0 = time.perf_counter()
        with torch.no_grad():
            adv, ret = gae(rew, vals, dones, torch.zeros(N), torch.zeros(N))
        B = T * N
        b_obs, b_act = obs.reshape(B, -1), acts.reshape(B, -1)
        b_logp, b_adv, b_ret, b_val = logps.reshape(B), adv.reshape(B), ret.reshape(B), vals.reshape(B)
        mb = B // 4
        for _ in range(a.epochs):
            perm = torch.randperm(B)
            for s in range(0, B - mb + 1, mb):
                idx = perm[s:s + mb]
                _, lp, ent, v = m.get_action_and_value(b_obs[idx], b_act[idx])
                logratio = lp - b_logp[idx]
                ratio = logratio.exp()
                with torch.no_grad():
                    kl = ((ratio - 1) - logratio).mean().item()
                    _ = ((ratio - 1.0).abs() > 0.2).float().mean().item()
                ad = b_adv[idx]
                ad = (ad - ad.mean()) / (ad.std() + 1e-8)
                pg = torch.max(-ad * ratio, -ad * torch.clamp(ratio, 0.8, 1.2)).mean()
                vu = (v - b_ret[idx]) ** 2
                vc = (b_val[idx] + torch.clamp(v - b_val[idx], -0.2, 0.2) - b_ret[idx]) ** 2
                vl = 0.5 * torch.max(vu, vc).mean()
                loss = pg - 0.0 * ent.mean() + 0.5 * vl
                opt.zero_grad()
                loss.backward()
                nn.utils.clip_grad_norm_(m.parameters(), 1.0)
                opt.step()
                if kl > 0.02:
                    lr = max(1e-6, lr / 1.5)
                elif kl < 0.005:
                    lr = min(1e-2, lr * 1.5)
                for g in opt.param_groups:
                    g["lr"] = lr
                _ = (loss.item(), pg.item(), vl.item(), ent.mean().item())
        with torch.no_grad():  # the normaliser update after the update, as in C++
            bm, bv = b_obs.mean(0), b_obs.var(0, unbiased=False)
            m.mean.copy_(bm), m.var.copy_(bv)
        best = min(best, time.perf_counter() - t0)
    if prof:
        prof.__exit__(None, None, None)
        prof.export_chrome_trace(a.trace)
    print("python_update_s %.4f" % best)


if __name__ == "__main__":
    main()
