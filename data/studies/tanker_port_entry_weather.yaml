# How often does KVLCC2 stray more than 150 m from the entrance track, and how small does her
# under-keel clearance get, when the north-easterly wind, its gusts, the swell and the approach
# speed vary? The base is the bundled port entry (data/scenarios/tanker_port_entry.yaml): track
# keeping over three legs with a PID autopilot, a tidal cross current and a shoaling approach.
# The wind speed is normal about 12 m/s (sd 3, truncated to 4-22 m/s), its direction von Mises
# about 45 deg (kappa 8: a circular sd of about 21 deg), the gusts and the sea are a new
# realisation in every run (fresh seeds), and the approach speed is uniform in 5-7 kn.
format: mmgkit-study/1
name: Tanker port entry, weather and approach speed varied
scenario: ../scenarios/tanker_port_entry.yaml
seed: 2026
runs: 200
parameters:
  - name: scenario.environment.wind.speed
    unit: m/s
    normal: {mean: 12, sd: 3, min: 4, max: 22}
  - name: scenario.environment.wind.from
    unit: deg
    von_mises: {mean: 45, kappa: 8}
  - name: scenario.environment.wind.gusts.seed
    seed: true
  - name: scenario.environment.waves.seed
    seed: true
  - name: scenario.initial.speed
    unit: kn
    uniform: {min: 5, max: 7}
outputs:
  - course_keeping.max_cross_track_m
  - course_keeping.rms_heading_error_deg
  - course_keeping.rms_rudder_deg
  - min_under_keel_clearance_m
  - duration_s
  - end
time_series: [0, 1]
exceedance:
  - {output: course_keeping.max_cross_track_m, above: 150}
  - {output: min_under_keel_clearance_m, below: 1.5}
