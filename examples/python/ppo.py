#!/usr/bin/env python3
"""PPO on mjnav.VectorEnv in one page: trained on the split's trained targets (`--suite trained`,
stop off), exported to TorchScript, and scored by `mjnav bench --agent torchscript:` beside the
random walk on the same tasks. Besides PPO's clipped policy loss, value loss and entropy bonus
it keeps the paper's ground-truth term (alpha_gt): cross-entropy with the expert's optimal
actions from info["optimal_actions"]. Moves that collide (info["action_mask"]) are masked out,
so sampling from the policy is what bench does with a stochastic agent (it draws again when a
draw collides).

  PYTHONPATH=build/python /usr/bin/python3 examples/python/ppo.py [--data D --split S] [--check]"""
import json
import os

import numpy as np
import torch

import example_houses


class Agent(torch.nn.Module):
    """Actor and critic on the K depth views and the target view, pooled to 8 x 8, and the previous
    action: mjnav's TorchScript contract (README, "Bring your own agent")."""

    def __init__(self, views: int):
        super().__init__()
        self.mjnav_modality = "depth"
        self.mjnav_views = views
        self.mjnav_goal = "view"
        self.mjnav_name = "PPO (example)"
        self.mjnav_stochastic = True  # bench draws from the softmax, as training does
        self.pool = torch.nn.AdaptiveAvgPool2d(8)
        self.body = torch.nn.Sequential(torch.nn.Linear((views + 1) * 64 + 7, 256), torch.nn.Tanh(),
                                        torch.nn.Linear(256, 256), torch.nn.Tanh())
        self.policy = torch.nn.Linear(256, 7)
        self.critic = torch.nn.Linear(256, 1)

    def features(self, views, goal, prev_action):
        b = views.shape[0]
        seen = self.pool(views.flatten(0, 1)).reshape(b, -1)  # [B, K * 64], metres
        wanted = self.pool(goal).reshape(b, -1)  # [B, 64]
        prev = torch.nn.functional.one_hot(prev_action + 1, 8)[:, 1:].float()  # -1: all zeros
        return self.body(torch.cat([(seen / 5.0).clamp(0, 1), (wanted / 5.0).clamp(0, 1), prev], 1))

    def forward(self, views, goal, prev_action):
        return self.policy(self.features(views, goal, prev_action))

    @torch.jit.export
    def value(self, views, goal, prev_action):
        return self.critic(self.features(views, goal, prev_action)).squeeze(1)


def inputs(obs):
    """The env's observation as the contract's tensors: views [B, K, 1, H, W], goal [B, 1, H, W]."""
    return (torch.from_numpy(obs["depth"]).unsqueeze(2), torch.from_numpy(obs["target_depth"]).unsqueeze(1),
            torch.from_numpy(obs["prev_action"]))


def masked(logits, mask):
    return logits.masked_fill(~mask, -1e9)


def train(mjnav, args, data, split):
    envs = mjnav.VectorEnv(data, split, num_envs=args.envs, suite="trained", stop=False, tasks_per_group=200,
                           seed=args.seed)
    agent = Agent(envs.single_observation_space["depth"].shape[0])
    optimizer = torch.optim.Adam(agent.parameters(), lr=args.lr)
    obs, info = envs.reset(seed=args.seed)
    ended = np.zeros(envs.num_envs, dtype=bool)
    finished = []  # (success) of training episodes, for the log
    for iteration in range(args.iterations):
        batch = {k: [] for k in ("x", "mask", "optimal", "action", "logp", "value", "reward", "term", "ended", "used")}
        for t in range(args.rollout):
            x = inputs(obs)
            mask = torch.from_numpy(info["action_mask"])
            with torch.no_grad():
                dist = torch.distributions.Categorical(logits=masked(agent(*x), mask))
                action = dist.sample()
                value = agent.value(*x)
            used = ~ended  # an episode that ended at the last step ignores this action (autoreset)
            obs, reward, terminated, truncated, info_next = envs.step(action.numpy())
            finished += [bool(s) for s in info_next["success"][(terminated | truncated) & used]]
            for key, v in zip(batch, (x, mask, torch.from_numpy(info["optimal_actions"]), action, dist.log_prob(action),
                                      value, torch.from_numpy(reward).float(), torch.from_numpy(terminated),
                                      torch.from_numpy(terminated | truncated), torch.from_numpy(used))):
                batch[key].append(v)
            info, ended = info_next, terminated | truncated
        with torch.no_grad():
            next_value = agent.value(*inputs(obs))
        # GAE: a truncated episode bootstraps from its final observation's value (the next step's).
        values = torch.stack(batch["value"] + [next_value])
        advantage = torch.zeros(args.rollout, envs.num_envs)
        running = torch.zeros(envs.num_envs)
        for t in reversed(range(args.rollout)):
            delta = batch["reward"][t] + args.gamma * values[t + 1] * (~batch["term"][t]) - values[t]
            running = delta + args.gamma * args.lam * (~batch["ended"][t]) * running
            advantage[t] = running
        returns = advantage + values[:-1]
        used = torch.stack(batch["used"]).flatten()
        flat = lambda key: torch.stack(batch[key]).flatten(0, 1)[used]
        x = [torch.cat([b[i] for b in batch["x"]])[used] for i in range(3)]
        mask, optimal, action, old_logp = flat("mask"), flat("optimal"), flat("action"), flat("logp")
        adv, ret = advantage.flatten()[used], returns.flatten()[used]
        adv = (adv - adv.mean()) / (adv.std() + 1e-8)
        for epoch in range(args.epochs):
            for chunk in torch.randperm(len(action)).split(args.minibatch):
                logits = masked(agent(*[v[chunk] for v in x]), mask[chunk])
                dist = torch.distributions.Categorical(logits=logits)
                ratio = (dist.log_prob(action[chunk]) - old_logp[chunk]).exp()
                policy_loss = -torch.min(ratio * adv[chunk], ratio.clamp(1 - args.clip, 1 + args.clip) * adv[chunk]).mean()
                value_loss = (agent.value(*[v[chunk] for v in x]) - ret[chunk]).pow(2).mean()
                # alpha_gt: -log of the probability the policy gives the expert's optimal actions.
                log_p = torch.log_softmax(logits, 1)
                expert = optimal[chunk] & mask[chunk]
                has = expert.any(1)
                gt_loss = -torch.logsumexp(log_p.masked_fill(~expert, -1e9), 1)[has].mean() if has.any() else 0.0
                loss = policy_loss + 0.5 * value_loss - 0.01 * dist.entropy().mean() + args.gt_weight * gt_loss
                optimizer.zero_grad()
                loss.backward()
                torch.nn.utils.clip_grad_norm_(agent.parameters(), 0.5)
                optimizer.step()
        recent = finished[-200:]
        print(f"iteration {iteration + 1}/{args.iterations}: training SR {100 * np.mean(recent) if recent else 0:.1f}% "
              f"over the last {len(recent)} episodes", flush=True)
    envs.close()
    return agent


def main():
    args = example_houses.arguments(__doc__.splitlines()[0], lambda p: (
        p.add_argument("--iterations", type=int, default=30, help="PPO iterations (rollout x envs steps each)"),
        p.add_argument("--envs", type=int, default=32, help="environments stepped together"),
        p.add_argument("--rollout", type=int, default=64, help="steps per environment per iteration"),
        p.add_argument("--epochs", type=int, default=4), p.add_argument("--minibatch", type=int, default=512),
        p.add_argument("--lr", type=float, default=1e-3), p.add_argument("--gamma", type=float, default=0.99),
        p.add_argument("--lam", type=float, default=0.95), p.add_argument("--clip", type=float, default=0.2),
        p.add_argument("--gt-weight", type=float, default=0.5, help="the ground-truth term's weight (alpha_gt)"),
        p.add_argument("--tasks-per-group", type=int, default=50, help="bench tasks per category"),
        p.add_argument("--check", action="store_true", help="fail unless PPO beats the random walk's SR in bench")))
    torch.manual_seed(args.seed)
    torch.set_num_threads(2)
    mjnav = example_houses.import_mjnav()
    data, split = example_houses.data_and_split(args)
    agent = train(mjnav, args, data, split)
    os.makedirs(args.work, exist_ok=True)
    model = os.path.join(args.work, "ppo.pt")
    torch.jit.script(agent).save(model)
    out = os.path.join(args.work, "bench")
    example_houses.run(args, "bench", "--data", data, "--split", split, "--suite", "trained", "--stop", "off",
                       "--tasks-per-group", str(args.tasks_per_group), "--seed", str(args.seed), "--maps", "2",
                       "--agent", f"torchscript:{model}", "--agent", "random", "--out", out, "--force")
    scores = json.load(open(os.path.join(out, "scores.json")))
    sr = {a["agent"]: a["runs"][0]["Average"]["sr"] for a in scores["agents"]}
    for name, value in sr.items():
        print(f"mjnav bench, trained targets, stop off: {name}: SR {100 * value:.1f}%")
    print(f"tables, curves and maps: {out}/table.md, {out}/maps/")
    if args.check:
        assert sr["PPO (example)"] > sr["Random Walk"], sr


if __name__ == "__main__":
    main()
