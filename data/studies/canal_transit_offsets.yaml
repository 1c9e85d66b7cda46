# How close does KVLCC2 come to the canal's banks when she enters it off the centre line, at a
# speed and with an autopilot gain that vary? The base is the bundled canal transit
# (data/scenarios/canal_transit.yaml: 160 m bottom width, 1:3 banks, h/d 1.25, Vantorre et al.
# 2003 bank forces, a heading autopilot). Her initial offset towards the east bank is normal about
# 20 m (sd 10 m, truncated at 0 and 45 m), her speed uniform in 5-8 kn, the autopilot's gain
# uniform in 1.5-4. The run ends 3 km on, or at a bank contact. Beam 58 m: 51 m of the bottom
# width's half is left at the centre line, 80 - 29 = 51 m to the toe line.
format: mmgkit-study/1
name: Canal transit, entry offset, speed and autopilot gain varied
scenario: ../scenarios/canal_transit.yaml
seed: 1869
runs: 10000
parameters:
  - name: scenario.initial.position.y
    unit: m
    normal: {mean: 20, sd: 10, min: 0, max: 45}
  - name: scenario.initial.speed
    unit: kn
    uniform: {min: 5, max: 8}
  - name: scenario.autopilot.gain
    uniform: {min: 1.5, max: 4}
outputs:
  - min_bank_clearance_m
  - min_under_keel_clearance_m
  - max_squat_m
  - course_keeping.max_heading_error_deg
  - course_keeping.rms_rudder_deg
  - end
time_series: [0]
exceedance:
  - {output: min_bank_clearance_m, below: 20}
  - {output: min_bank_clearance_m, below: 10}
  - {output: min_under_keel_clearance_m, below: 3}
