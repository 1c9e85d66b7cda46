format: mmgkit-study/1
name: seed for the fuzzer
command: [zigzag, kvlcc2, --rudder, "10"]
seed: 3
runs: 4
parameters:
  - {name: --speed, unit: kn, grid: {from: 10, to: 16, step: 0.5}}
  - {name: --wind-from, unit: deg, von_mises: {mean: 90, kappa: 0.5}}
  - {name: --wind, unit: m/s, normal: {mean: 10, sd: 4, min: 0, max: 30}}
  - {name: ship.hull.N_r, uniform: {min: -0.06, max: -0.04}}
  - {name: --seed, seed: true}
outputs: [overshoots_deg.0, overshoots_deg.1]
time_series: [0]
exceedance:
  - {output: overshoots_deg.0, above: 10}
