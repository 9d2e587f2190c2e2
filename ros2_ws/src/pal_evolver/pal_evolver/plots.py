"""Plots of runs: one run's fitness, the paper's Figure 5, and the scheme comparison (Agg)."""

import numpy as np

from pal_evolver.run_files import read_csv

FIGURE5_GENERATIONS = (0, 50, 200, 500, 1000, 2000, 5000)
TARGET = 14000.0


def pyplot():
    """matplotlib.pyplot on the Agg backend (no display)."""
    # lazy: matplotlib is heavy, and only a plot needs it
    import matplotlib
    matplotlib.use('Agg')
    import matplotlib.pyplot as plt
    return plt


def plot_run(csv_path, png_path, title=''):
    """Stage 1: best solo fitness of A and B; stage 2: elite and best-so-far team fitness."""
    rows = read_csv(csv_path)
    plt = pyplot()
    fig, (ax1, ax2) = plt.subplots(1, 2, figsize=(10, 4), gridspec_kw={'width_ratios': [1, 2]})
    s1 = [r for r in rows if r['stage'] == 1]
    s2 = [r for r in rows if r['stage'] == 2]
    if s1:
        g = [r['generation'] for r in s1]
        ax1.plot(g, [r['elite_fitness_a'] for r in s1], label='A: box y')
        ax1.plot(g, [r['elite_fitness_b'] for r in s1], label='B: box x')
        ax1.legend(loc='lower right')
    ax1.set(title='stage 1: approach cycles (alone)', xlabel='generation',
            ylabel='best solo fitness (units)', ylim=(0, 260))
    if s2:
        g = [r['generation'] for r in s2]
        ax2.plot(g, [r['elite_team_fitness'] for r in s2], lw=0.6, alpha=0.7,
                 label="generation's elite team")
        ax2.plot(g, [r['best_so_far_team_fitness'] for r in s2], lw=1.5, label='best so far')
        ax2.axhline(TARGET, color='grey', ls=':', lw=1, label='14,000')
        ax2.legend(loc='lower right')
    ax2.set(title='stage 2: team', xlabel='generation', ylabel='team fitness',
            ylim=(0, 15625 * 1.02))
    if title:
        fig.suptitle(title)
    fig.tight_layout()
    fig.savefig(png_path, dpi=100)
    plt.close(fig)


def plot_figure5(series, png_path, generations=FIGURE5_GENERATIONS):
    """The paper's Figure 5: each run's elite-team fitness at `generations`, average in bold.

    series: list of (label, [fitness at each of generations]).
    """
    plt = pyplot()
    fig, ax = plt.subplots(figsize=(7, 4.5))
    values = np.array([v for _, v in series], dtype=float)
    for label, v in series:
        ax.plot(generations, v, marker='o', ms=3, lw=1, label=label)
    ax.plot(generations, np.nanmean(values, axis=0), color='black', lw=3, label='average')
    ax.axhline(TARGET, color='grey', ls=':', lw=1)
    ax.set(xlabel='generation', ylabel='fitness of the elite team', ylim=(0, 16000),
           title='Box pushing: elite team of each run (Figure 5)')
    ax.legend(loc='lower right', fontsize=8)
    fig.tight_layout()
    fig.savefig(png_path, dpi=100)
    plt.close(fig)


def plot_compare(curves, png_path):
    """Median best-so-far team fitness against trials, IQR shaded, one curve per scheme.

    curves: {scheme: (trials (n_points,), values (n_seeds, n_points))}.
    """
    plt = pyplot()
    fig, ax = plt.subplots(figsize=(8, 5))
    for scheme, (trials, values) in curves.items():
        values = np.asarray(values, dtype=float)
        q1, med, q3 = np.nanpercentile(values, [25, 50, 75], axis=0)
        line, = ax.plot(trials, med, lw=1.8, label=f'{scheme} (n={values.shape[0]})')
        ax.fill_between(trials, q1, q3, color=line.get_color(), alpha=0.2, lw=0)
    ax.axhline(TARGET, color='grey', ls=':', lw=1)
    ax.set_xscale('log')
    ax.set(xlabel='trials evaluated (both stages)', ylabel='best team fitness so far',
           ylim=(0, 16000), title='Partner schemes: median and IQR over seeds')
    ax.legend(loc='lower right')
    fig.tight_layout()
    fig.savefig(png_path, dpi=100)
    plt.close(fig)


def plot_fidelity(cells, png_path):
    """Each grid cell's average elite team fitness at Figure 5's generations, one line each.

    cells: list of (name, generations, average fitness at them).
    """
    plt = pyplot()
    fig, ax = plt.subplots(figsize=(8, 5))
    for name, generations, average in cells:
        ax.plot(generations, average, marker='o', ms=3, lw=1.4, label=name)
    ax.axhline(TARGET, color='grey', ls=':', lw=1)
    ax.set(xlabel='generation', ylabel='average fitness of the elite team', ylim=(0, 16000),
           title='Fidelity grid: average elite team of each cell (Figure 5)')
    if cells:
        ax.legend(loc='lower right', fontsize=7, ncol=2)
    fig.tight_layout()
    fig.savefig(png_path, dpi=100)
    plt.close(fig)
