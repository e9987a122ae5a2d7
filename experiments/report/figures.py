"""The paper's figures from summaries: Fig. 5/7 (bubble chart of time and success, cost per
difficulty) and Fig. 6 (unicycle and car-with-trailer panels)."""

import matplotlib

matplotlib.use("Agg")  # files only, no display needed
import matplotlib.pyplot as plt  # noqa: E402

from results_data import mean  # noqa: E402


def _label(group):
    return group.replace("_", " ")


def bubble_chart(summaries, groups, configs, title, path):
    """Circle area: success rate; colour: mean time to solution (solved runs). Unsolved cells: a cross."""
    fig, ax = plt.subplots(figsize=(4.5 + 1.5 * len(groups), 1.4 + 0.55 * len(configs)))
    xs, ys, sizes, colours = [], [], [], []
    for yi, config in enumerate(configs):
        for xi, group in enumerate(groups):
            s = summaries.get((group, config))
            if s is None:
                continue
            if s.solved == 0:
                ax.plot(xi, yi, "x", color="grey")
                ax.annotate("0 %", (xi, yi), textcoords="offset points", xytext=(0, -14), ha="center", fontsize=7)
                continue
            xs.append(xi)
            ys.append(yi)
            sizes.append(60 + 900 * s.success)
            colours.append(mean(s.times))
            ax.annotate(f"{100 * s.success:.0f} %, {mean(s.times):.2f} s", (xi, yi), textcoords="offset points",
                        xytext=(0, -18), ha="center", fontsize=7)
    if xs:
        points = ax.scatter(xs, ys, s=sizes, c=colours, cmap="viridis_r", alpha=0.8, edgecolors="black")
        fig.colorbar(points, ax=ax, label="mean time to solution (s)")
    ax.set_xticks(range(len(groups)), [_label(g) for g in groups])
    ax.set_yticks(range(len(configs)), configs)
    ax.set_xlim(-0.6, len(groups) - 0.4)
    ax.set_ylim(-0.7, len(configs) - 0.4)
    ax.set_title(title + "\n(circle area: success rate; colour: mean time)", fontsize=9)
    fig.tight_layout()
    fig.savefig(path, dpi=150)
    plt.close(fig)


def _bars(ax, summaries, groups, configs, metric, ylabel):
    """Grouped bars of mean `metric` over solved runs, with [min, max] whiskers."""
    width = 0.8 / max(len(configs), 1)
    for ci, config in enumerate(configs):
        for gi, group in enumerate(groups):
            s = summaries.get((group, config))
            values = getattr(s, metric) if s else []
            if not values:
                continue
            m = mean(values)
            x = gi - 0.4 + width * (ci + 0.5)
            ax.bar(x, m, width, color=f"C{ci % 10}", label=config)  # repeats are merged by _dedup_legend
            ax.errorbar(x, m, yerr=[[m - min(values)], [max(values) - m]], color="black", capsize=2, linewidth=0.8)
    ax.set_xticks(range(len(groups)), [_label(g) for g in groups])
    ax.set_ylabel(ylabel)


def _dedup_legend(ax, **kwargs):
    handles, labels = ax.get_legend_handles_labels()
    unique = {}
    for h, l in zip(handles, labels):
        unique.setdefault(l, h)
    if unique:
        ax.legend(unique.values(), unique.keys(), **kwargs)


def cost_chart(summaries, groups, configs, title, path):
    fig, ax = plt.subplots(figsize=(2 + 1.8 * len(groups), 4))
    _bars(ax, summaries, groups, configs, "costs", "solution cost (m), mean [min, max]")
    _dedup_legend(ax, fontsize=7, ncol=2)
    ax.set_title(title)
    fig.tight_layout()
    fig.savefig(path, dpi=150)
    plt.close(fig)


def vehicle_panels(summaries, vehicles, configs, path):
    """One row per vehicle scenario: time, cost and success per configuration (the paper's Fig. 6)."""
    fig, axes = plt.subplots(len(vehicles), 3, figsize=(12, 3.2 * len(vehicles)), squeeze=False)
    for row, vehicle in enumerate(vehicles):
        present = [c for c in configs if (vehicle, c) in summaries]
        stats = [summaries[(vehicle, c)] for c in present]
        xs = range(len(present))
        time_means = [mean(s.times) if s.times else 0.0 for s in stats]
        cost_means = [mean(s.costs) if s.costs else 0.0 for s in stats]
        colours = [f"C{i % 10}" for i in xs]
        axes[row][0].bar(xs, time_means, color=colours)
        axes[row][0].set_ylabel(f"{_label(vehicle)}\nmean time (s)")
        axes[row][1].bar(xs, cost_means, color=colours)
        axes[row][1].set_ylabel("mean cost (m)")
        axes[row][2].bar(xs, [100 * s.success for s in stats], color=colours)
        axes[row][2].set_ylabel("success (%)")
        axes[row][2].set_ylim(0, 105)
        for ax in axes[row]:
            ax.set_xticks(list(xs), present, rotation=30, ha="right", fontsize=7)
        for i, s in enumerate(stats):
            if not s.times:
                axes[row][0].annotate("none solved", (i, 0), ha="center", va="bottom", fontsize=6, rotation=90)
    fig.tight_layout()
    fig.savefig(path, dpi=150)
    plt.close(fig)


def success_over_time(runs, group, configs, path):
    """Planner Arena's view: the share of runs solved by each time, every budget at once."""
    import numpy as np
    fig, ax = plt.subplots(figsize=(9, 4))
    for i, config in enumerate(configs):
        mine = [r for r in runs if r.config == config]
        if not mine:
            continue
        times = sorted(r.time for r in mine if r.solved)
        budget = max(r.time for r in mine)
        xs = np.concatenate([[0.0], times, [budget]]) if times else np.array([0.0, budget])
        ys = np.concatenate([[0.0], np.arange(1, len(times) + 1) / len(mine), [len(times) / len(mine)]]) \
            if times else np.array([0.0, 0.0])
        ax.step(xs, 100 * ys, where="post", color=f"C{i % 10}", label=f"{config} ({len(times)}/{len(mine)})")
    ax.set_xscale("log")
    ax.set_xlabel("time (s), log scale")
    ax.set_ylabel("runs solved by then (%)")
    ax.set_ylim(-2, 102)
    ax.set_title(f"{_label(group)}: success against time")
    ax.legend(fontsize=6, loc="upper left", bbox_to_anchor=(1.01, 1.0))
    fig.tight_layout()
    fig.savefig(path, dpi=150)
    plt.close(fig)


def distributions(runs, group, configs, path):
    """Time and cost of the solved runs per configuration, as box plots with every run shown."""
    present = [c for c in configs if any(r.config == c for r in runs)]
    fig, axes = plt.subplots(1, 2, figsize=(10, 1.5 + 0.45 * len(present)), squeeze=False)
    for ax, metric, xlabel in ((axes[0][0], "time", "time to solution (s), solved runs, log scale"),
                               (axes[0][1], "cost", "path cost, solved runs")):
        data = [[getattr(r, metric) for r in runs if r.config == c and r.solved] for c in present]
        shown = [d if d else [float("nan")] for d in data]
        ax.boxplot(shown, vert=False, labels=[f"{c} ({len(d)} solved)" for c, d in zip(present, data)], widths=0.6)
        for i, d in enumerate(data):
            ax.plot(d, [i + 1] * len(d), "|", color="C0", alpha=0.5)
        if metric == "time":
            ax.set_xscale("log")
        ax.set_xlabel(xlabel)
        ax.tick_params(axis="y", labelsize=6)
    fig.suptitle(f"{_label(group)}: time and cost distributions", fontsize=9)
    fig.tight_layout()
    fig.savefig(path, dpi=150)
    plt.close(fig)
