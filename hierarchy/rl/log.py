"""The training log: progress.csv (one row per evaluation), TensorBoard when installed, the learning-curve figure."""

from __future__ import annotations

import csv
from pathlib import Path

COUNT_COLUMNS = ("step", "episodes")


def _parse(column: str, text: str) -> int | float | None:
    """A progress.csv cell as it was written: counts as integers, empty cells as None."""
    if text in ("", "None"):
        return None
    return int(text) if column in COUNT_COLUMNS else float(text)


class TrainingLog:
    """progress.csv, optional TensorBoard, and the learning-curve figure."""

    columns = ("step", "episodes", "train_wall_s", "return_mean_20", "loss_mean", "epsilon", "env_steps_per_s",
               "updates_per_s", "eval_mean_speed_mps", "eval_collisions_at_fault", "fsm_mean_speed_mps",
               "eval_score_mps")

    def __init__(self, out: Path, resume: bool):
        self.path = out / "progress.csv"
        self.rows: list[dict] = []
        if resume and self.path.exists():
            with self.path.open() as f:
                self.rows = [{k: _parse(k, v) for k, v in row.items()} for row in csv.DictReader(f)]
        try:
            from torch.utils.tensorboard import SummaryWriter

            self.tensorboard = SummaryWriter(str(out / "tensorboard"))
        except Exception:  # noqa: BLE001 - TensorBoard is optional
            self.tensorboard = None

    def write(self, row: dict) -> None:
        self.rows.append(row)
        with self.path.open("w", newline="") as f:
            writer = csv.DictWriter(f, fieldnames=self.columns)
            writer.writeheader()
            writer.writerows(self.rows)
        if self.tensorboard is not None:
            for key, value in row.items():
                if key != "step" and value is not None:
                    self.tensorboard.add_scalar(key, value, row["step"])

    def plot(self, path: Path) -> None:
        import matplotlib

        matplotlib.use("Agg")
        import matplotlib.pyplot as plt

        steps = [r["step"] for r in self.rows]
        fig, (top, bottom) = plt.subplots(2, 1, figsize=(8, 7), sharex=True)
        top.plot(steps, [r["return_mean_20"] for r in self.rows], label="training return (mean of last 20 episodes)")
        top.set_ylabel("return")
        top.grid(alpha=0.3)
        top.legend()
        evals = [r for r in self.rows if r["eval_mean_speed_mps"] is not None]
        bottom.plot([r["step"] for r in evals], [r["eval_mean_speed_mps"] for r in evals], "o-", label="DQN (greedy)")
        bottom.plot([r["step"] for r in evals], [r["fsm_mean_speed_mps"] for r in evals], "k--", label="FSM baseline")
        for r in evals:
            if r["eval_collisions_at_fault"]:
                bottom.annotate("collision", (r["step"], r["eval_mean_speed_mps"]), color="red")
        bottom.set(xlabel="environment steps (tactical decisions)", ylabel="mean speed on held-out seeds [m/s]")
        bottom.grid(alpha=0.3)
        bottom.legend()
        fig.tight_layout()
        fig.savefig(path, dpi=100)
        plt.close(fig)
