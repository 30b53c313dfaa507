format: 1
name: small
seed: 11
seeds: 2
minutes: 0.25
scenarios: [tiny.yaml]
grid:
  epsilon: [0.25, 0.5]
  delta: [0.5, 1.0]
  lambda: [delta]
  loss: [0.0, 0.5]
plots: [heatmaps, headline]
recommend: {target_loss: 0.4}
