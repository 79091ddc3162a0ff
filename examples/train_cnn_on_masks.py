"""Train the paper's small CNN in PyTorch on PLGA masks exported by plga_bench, and have it judged by the
suite (docs/python.md). The network scores each thing of a scene for each choice role from two channels:
the scene's mask and the thing's silhouette, both 36 x 72; the chosen things are executed by the family's
routine in Bullet and judged by the scenario's success rule.

    PYTHONPATH=build/python /usr/bin/python3 examples/train_cnn_on_masks.py ripe --features relevant
    (--features language gives LGA's mask: the same network, the command's features only)
"""
import argparse

import numpy as np
import torch
import torch.nn as nn

import plga_bench


class ThingScorer(nn.Module):
    """The authors' convolutional trunk (8x8/4, 4x4/2, 3x3/1, with batch norm) on mask + silhouette, then
    one score per choice role."""

    def __init__(self, roles):
        super().__init__()
        self.trunk = nn.Sequential(
            nn.Conv2d(2, 32, 8, stride=4), nn.ReLU(), nn.BatchNorm2d(32),
            nn.Conv2d(32, 64, 4, stride=2), nn.ReLU(), nn.BatchNorm2d(64),
            nn.Conv2d(64, 32, 3, stride=1), nn.LeakyReLU(), nn.BatchNorm2d(32),
            nn.Flatten())
        self.head = nn.Linear(160, roles)

    def forward(self, x):
        return self.head(self.trunk(x))


def samples(mask, silhouettes):
    """One 2 x 36 x 72 sample per thing: the scene's mask and the thing's silhouette, in [0, 1]."""
    scene = np.repeat(mask[None], len(silhouettes), axis=0)
    return torch.from_numpy(np.stack([scene, silhouettes], axis=1).astype(np.float32) / 255.0)


def main():
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("scenario", nargs="?", default="ripe")
    parser.add_argument("--features", default="relevant", choices=["relevant", "language"])
    parser.add_argument("--seed", type=int, default=0)
    parser.add_argument("--epochs", type=int, default=200)
    parser.add_argument("--out", default=None, help="write the item record there")
    args = parser.parse_args()
    torch.manual_seed(args.seed)
    torch.set_num_threads(1)  # deterministic

    demos = plga_bench.demos(args.scenario, seed=args.seed, features=args.features)
    env = plga_bench.make(args.scenario, seed=args.seed, split="train")
    roles = [r["name"] for r in env.spec["choice_roles"]]
    one = [r["one"] for r in env.spec["choice_roles"]]
    inputs, labels = [], []
    for i in range(len(env)):  # the demonstrations' states, observed again for their things
        obs, _ = env.reset(i)
        inputs.append(samples(demos["masks"][i], plga_bench.thing_masks(obs)))
        choice = demos["choices"][i]
        label = [[float(k == choice[r] if o else k in choice[r]) for r, o in zip(roles, one)]
                 for k in range(len(obs["things"]))]
        labels.append(torch.tensor(label))
    x, y = torch.cat(inputs), torch.cat(labels)

    model = ThingScorer(len(roles))
    optimiser = torch.optim.Adam(model.parameters(), lr=1e-3)
    loss_of = nn.BCEWithLogitsLoss()
    model.train()
    for _ in range(args.epochs):
        loss = loss_of(model(x), y)
        optimiser.zero_grad()
        loss.backward()
        optimiser.step()
    model.eval()

    features = demos["features"]

    def policy(obs):
        with torch.no_grad():
            scores = model(samples(plga_bench.mask(obs, features), plga_bench.thing_masks(obs))).numpy()
        action, taken = {}, set()
        for r, (role, single) in enumerate(zip(roles, one)):
            order = [k for k in np.argsort(-scores[:, r]) if k not in taken]
            if single:
                action[role] = int(order[0])
                taken.add(int(order[0]))
            else:
                action[role] = [int(k) for k in order if scores[k, r] > 0]
        return action

    record = plga_bench.evaluate(args.scenario, policy, seed=args.seed, name="torch-" + args.features, out=args.out)
    print("%s, %s masks, seed %d: final loss %.4f, test success %.2f (%s)" % (
        args.scenario, args.features, args.seed, float(loss), record["success_rate"],
        ", ".join(t["outcome"] for t in record["tests"])))


if __name__ == "__main__":
    main()
