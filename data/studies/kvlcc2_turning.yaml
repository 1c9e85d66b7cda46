# KVLCC2 35 deg turning circles (720 deg, the command's default) to starboard with the approach
# speed, the rudder angle and the yaw damping varied: a designer's sweep, and the throughput
# benchmark of the batch issue (10^5 runs: mmgkit batch data/studies/kvlcc2_turning.yaml -o DIR).
# N_r about Yasukawa & Yoshimura (2015)'s -0.049 with a 10 % standard deviation, the spread of
# the estimators across ships (docs/estimators_across_ships.md).
format: mmgkit-study/1
name: KVLCC2 turning, approach speed, rudder angle and N_r varied
command: turn kvlcc2
seed: 2015
runs: 50000
parameters:
  - name: --rudder
    unit: deg
    values: [20, 35]
  - name: --speed
    unit: kn
    uniform: {min: 12, max: 16.5}
  - name: ship.hull.N_r
    normal: {mean: -0.049, sd: 0.0049, min: -0.08, max: -0.02}
outputs: [advance_L, transfer_L, tactical_diameter_L, steady_speed_ratio, time_to_90_s]
exceedance:
  - {output: tactical_diameter_L, above: 5}
  - {output: advance_L, above: 4.5}
