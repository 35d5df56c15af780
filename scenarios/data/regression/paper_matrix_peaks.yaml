# Regression: the peak rebound and compression forces of the paper's section-4 rig
# matrix on the three base orifices (the default scenario, ../rig/paper_matrix.yaml,
# whose rig settings are repeated here: a scenario file cannot include another).
# Expected values: `raildyn run scenarios/data/rig/paper_matrix.yaml --json` (rtol 1e-6),
# summary keys <damper>.<case>.peak_{rebound,compression}_force, 7 significant digits.
# Tolerance 0.02 %: the solver's own error on these peaks, measured as the largest
# |value(rtol 1e-6) - value(rtol 1e-9)| / value over the matrix (`--set solver.rtol=1e-9`),
# is 3.4e-5 (0.0034 %, the README's rig_bench figure); another compiler, libm or CVODE
# build takes other steps and may move a peak by that much, so 6 x 3.4e-5 rounded up.
# A change of the model or its numerics beyond that fails. About 0.3 s.
kind: damper_rig
description: regression, paper section-4 matrix peaks, orifice3 = 0.4 / 0.5 / 0.6 mm
labels: [fast]
dampers:
  d04: ../dampers/paper_d04.yaml
  d05: ../dampers/paper_d05.yaml
  d06: ../dampers/paper_d06.yaml
motion:
  type: sine
  cases:
    - {amplitudes: [5 mm], frequencies: [0.2 Hz, 0.3 Hz, 0.4 Hz, 0.5 Hz]}
    - {amplitudes: [10 mm], frequencies: [0.2 Hz, 0.4 Hz]}
    - {amplitudes: [0.5 mm], frequencies: [2 Hz, 4 Hz, 6 Hz, 8 Hz, 10 Hz, 12 Hz, 15 Hz]}
    - {amplitudes: [1 mm], frequencies: [2 Hz, 3 Hz, 4 Hz, 5 Hz, 6 Hz]}
  cycles: 4
  evaluate_last_cycles: 1
  samples_per_cycle: 400
solver:
  rtol: 1e-6
expect:
  - {key: d04.sine_0.5mm_10Hz.peak_rebound_force, value: 12517.27 N, tolerance: 0.02 %}
  - {key: d04.sine_0.5mm_10Hz.peak_compression_force, value: 19873.79 N, tolerance: 0.02 %}
  - {key: d04.sine_0.5mm_12Hz.peak_rebound_force, value: 13264.72 N, tolerance: 0.02 %}
  - {key: d04.sine_0.5mm_12Hz.peak_compression_force, value: 21270.44 N, tolerance: 0.02 %}
  - {key: d04.sine_0.5mm_15Hz.peak_rebound_force, value: 13830.95 N, tolerance: 0.02 %}
  - {key: d04.sine_0.5mm_15Hz.peak_compression_force, value: 22604.83 N, tolerance: 0.02 %}
  - {key: d04.sine_0.5mm_2Hz.peak_rebound_force, value: 2229.912 N, tolerance: 0.02 %}
  - {key: d04.sine_0.5mm_2Hz.peak_compression_force, value: 4237.044 N, tolerance: 0.02 %}
  - {key: d04.sine_0.5mm_4Hz.peak_rebound_force, value: 5910.493 N, tolerance: 0.02 %}
  - {key: d04.sine_0.5mm_4Hz.peak_compression_force, value: 9776.076 N, tolerance: 0.02 %}
  - {key: d04.sine_0.5mm_6Hz.peak_rebound_force, value: 9126.33 N, tolerance: 0.02 %}
  - {key: d04.sine_0.5mm_6Hz.peak_compression_force, value: 14504.91 N, tolerance: 0.02 %}
  - {key: d04.sine_0.5mm_8Hz.peak_rebound_force, value: 11244.9 N, tolerance: 0.02 %}
  - {key: d04.sine_0.5mm_8Hz.peak_compression_force, value: 17762.26 N, tolerance: 0.02 %}
  - {key: d04.sine_10mm_0.2Hz.peak_rebound_force, value: 8524.835 N, tolerance: 0.02 %}
  - {key: d04.sine_10mm_0.2Hz.peak_compression_force, value: 14976.53 N, tolerance: 0.02 %}
  - {key: d04.sine_10mm_0.4Hz.peak_rebound_force, value: 29530.73 N, tolerance: 0.02 %}
  - {key: d04.sine_10mm_0.4Hz.peak_compression_force, value: 50835.54 N, tolerance: 0.02 %}
  - {key: d04.sine_1mm_2Hz.peak_rebound_force, value: 6910.927 N, tolerance: 0.02 %}
  - {key: d04.sine_1mm_2Hz.peak_compression_force, value: 11853.52 N, tolerance: 0.02 %}
  - {key: d04.sine_1mm_3Hz.peak_rebound_force, value: 11964.4 N, tolerance: 0.02 %}
  - {key: d04.sine_1mm_3Hz.peak_compression_force, value: 19390.93 N, tolerance: 0.02 %}
  - {key: d04.sine_1mm_4Hz.peak_rebound_force, value: 16559.94 N, tolerance: 0.02 %}
  - {key: d04.sine_1mm_4Hz.peak_compression_force, value: 26195.1 N, tolerance: 0.02 %}
  - {key: d04.sine_1mm_5Hz.peak_rebound_force, value: 20128.29 N, tolerance: 0.02 %}
  - {key: d04.sine_1mm_5Hz.peak_compression_force, value: 31596.25 N, tolerance: 0.02 %}
  - {key: d04.sine_1mm_6Hz.peak_rebound_force, value: 22695.47 N, tolerance: 0.02 %}
  - {key: d04.sine_1mm_6Hz.peak_compression_force, value: 35637.14 N, tolerance: 0.02 %}
  - {key: d04.sine_5mm_0.2Hz.peak_rebound_force, value: 2460.488 N, tolerance: 0.02 %}
  - {key: d04.sine_5mm_0.2Hz.peak_compression_force, value: 4916.357 N, tolerance: 0.02 %}
  - {key: d04.sine_5mm_0.3Hz.peak_rebound_force, value: 5030.029 N, tolerance: 0.02 %}
  - {key: d04.sine_5mm_0.3Hz.peak_compression_force, value: 9072.01 N, tolerance: 0.02 %}
  - {key: d04.sine_5mm_0.4Hz.peak_rebound_force, value: 8371.752 N, tolerance: 0.02 %}
  - {key: d04.sine_5mm_0.4Hz.peak_compression_force, value: 14330.29 N, tolerance: 0.02 %}
  - {key: d04.sine_5mm_0.5Hz.peak_rebound_force, value: 12342.58 N, tolerance: 0.02 %}
  - {key: d04.sine_5mm_0.5Hz.peak_compression_force, value: 21493.39 N, tolerance: 0.02 %}
  - {key: d05.sine_0.5mm_10Hz.peak_rebound_force, value: 11605.45 N, tolerance: 0.02 %}
  - {key: d05.sine_0.5mm_10Hz.peak_compression_force, value: 18195.14 N, tolerance: 0.02 %}
  - {key: d05.sine_0.5mm_12Hz.peak_rebound_force, value: 12441 N, tolerance: 0.02 %}
  - {key: d05.sine_0.5mm_12Hz.peak_compression_force, value: 19762.79 N, tolerance: 0.02 %}
  - {key: d05.sine_0.5mm_15Hz.peak_rebound_force, value: 13138.69 N, tolerance: 0.02 %}
  - {key: d05.sine_0.5mm_15Hz.peak_compression_force, value: 21325.3 N, tolerance: 0.02 %}
  - {key: d05.sine_0.5mm_2Hz.peak_rebound_force, value: 2194.952 N, tolerance: 0.02 %}
  - {key: d05.sine_0.5mm_2Hz.peak_compression_force, value: 3512.619 N, tolerance: 0.02 %}
  - {key: d05.sine_0.5mm_4Hz.peak_rebound_force, value: 5434.101 N, tolerance: 0.02 %}
  - {key: d05.sine_0.5mm_4Hz.peak_compression_force, value: 8286.994 N, tolerance: 0.02 %}
  - {key: d05.sine_0.5mm_6Hz.peak_rebound_force, value: 8251.57 N, tolerance: 0.02 %}
  - {key: d05.sine_0.5mm_6Hz.peak_compression_force, value: 12668.98 N, tolerance: 0.02 %}
  - {key: d05.sine_0.5mm_8Hz.peak_rebound_force, value: 10281.96 N, tolerance: 0.02 %}
  - {key: d05.sine_0.5mm_8Hz.peak_compression_force, value: 15936 N, tolerance: 0.02 %}
  - {key: d05.sine_10mm_0.2Hz.peak_rebound_force, value: 8524.822 N, tolerance: 0.02 %}
  - {key: d05.sine_10mm_0.2Hz.peak_compression_force, value: 11750.95 N, tolerance: 0.02 %}
  - {key: d05.sine_10mm_0.4Hz.peak_rebound_force, value: 29516.41 N, tolerance: 0.02 %}
  - {key: d05.sine_10mm_0.4Hz.peak_compression_force, value: 40253.3 N, tolerance: 0.02 %}
  - {key: d05.sine_1mm_2Hz.peak_rebound_force, value: 6688.751 N, tolerance: 0.02 %}
  - {key: d05.sine_1mm_2Hz.peak_compression_force, value: 9768.151 N, tolerance: 0.02 %}
  - {key: d05.sine_1mm_3Hz.peak_rebound_force, value: 11030.03 N, tolerance: 0.02 %}
  - {key: d05.sine_1mm_3Hz.peak_compression_force, value: 16403.08 N, tolerance: 0.02 %}
  - {key: d05.sine_1mm_4Hz.peak_rebound_force, value: 15007.38 N, tolerance: 0.02 %}
  - {key: d05.sine_1mm_4Hz.peak_compression_force, value: 22690.89 N, tolerance: 0.02 %}
  - {key: d05.sine_1mm_5Hz.peak_rebound_force, value: 18302.2 N, tolerance: 0.02 %}
  - {key: d05.sine_1mm_5Hz.peak_compression_force, value: 27960.24 N, tolerance: 0.02 %}
  - {key: d05.sine_1mm_6Hz.peak_rebound_force, value: 20827.47 N, tolerance: 0.02 %}
  - {key: d05.sine_1mm_6Hz.peak_compression_force, value: 32101.64 N, tolerance: 0.02 %}
  - {key: d05.sine_5mm_0.2Hz.peak_rebound_force, value: 2460.482 N, tolerance: 0.02 %}
  - {key: d05.sine_5mm_0.2Hz.peak_compression_force, value: 3814.62 N, tolerance: 0.02 %}
  - {key: d05.sine_5mm_0.3Hz.peak_rebound_force, value: 5030.036 N, tolerance: 0.02 %}
  - {key: d05.sine_5mm_0.3Hz.peak_compression_force, value: 7211.099 N, tolerance: 0.02 %}
  - {key: d05.sine_5mm_0.4Hz.peak_rebound_force, value: 8371.731 N, tolerance: 0.02 %}
  - {key: d05.sine_5mm_0.4Hz.peak_compression_force, value: 11598.32 N, tolerance: 0.02 %}
  - {key: d05.sine_5mm_0.5Hz.peak_rebound_force, value: 12340.95 N, tolerance: 0.02 %}
  - {key: d05.sine_5mm_0.5Hz.peak_compression_force, value: 16908.12 N, tolerance: 0.02 %}
  - {key: d06.sine_0.5mm_10Hz.peak_rebound_force, value: 10714.67 N, tolerance: 0.02 %}
  - {key: d06.sine_0.5mm_10Hz.peak_compression_force, value: 16439.18 N, tolerance: 0.02 %}
  - {key: d06.sine_0.5mm_12Hz.peak_rebound_force, value: 11603.16 N, tolerance: 0.02 %}
  - {key: d06.sine_0.5mm_12Hz.peak_compression_force, value: 18146.91 N, tolerance: 0.02 %}
  - {key: d06.sine_0.5mm_15Hz.peak_rebound_force, value: 12409.39 N, tolerance: 0.02 %}
  - {key: d06.sine_0.5mm_15Hz.peak_compression_force, value: 19920.7 N, tolerance: 0.02 %}
  - {key: d06.sine_0.5mm_2Hz.peak_rebound_force, value: 2189.447 N, tolerance: 0.02 %}
  - {key: d06.sine_0.5mm_2Hz.peak_compression_force, value: 2852.606 N, tolerance: 0.02 %}
  - {key: d06.sine_0.5mm_4Hz.peak_rebound_force, value: 5158.807 N, tolerance: 0.02 %}
  - {key: d06.sine_0.5mm_4Hz.peak_compression_force, value: 6897.035 N, tolerance: 0.02 %}
  - {key: d06.sine_0.5mm_6Hz.peak_rebound_force, value: 7549.875 N, tolerance: 0.02 %}
  - {key: d06.sine_0.5mm_6Hz.peak_compression_force, value: 10892.04 N, tolerance: 0.02 %}
  - {key: d06.sine_0.5mm_8Hz.peak_rebound_force, value: 9402.681 N, tolerance: 0.02 %}
  - {key: d06.sine_0.5mm_8Hz.peak_compression_force, value: 14089.51 N, tolerance: 0.02 %}
  - {key: d06.sine_10mm_0.2Hz.peak_rebound_force, value: 8524.804 N, tolerance: 0.02 %}
  - {key: d06.sine_10mm_0.2Hz.peak_compression_force, value: 9018.055 N, tolerance: 0.02 %}
  - {key: d06.sine_10mm_0.4Hz.peak_rebound_force, value: 29293.7 N, tolerance: 0.02 %}
  - {key: d06.sine_10mm_0.4Hz.peak_compression_force, value: 31285.66 N, tolerance: 0.02 %}
  - {key: d06.sine_1mm_2Hz.peak_rebound_force, value: 6569.016 N, tolerance: 0.02 %}
  - {key: d06.sine_1mm_2Hz.peak_compression_force, value: 7896.888 N, tolerance: 0.02 %}
  - {key: d06.sine_1mm_3Hz.peak_rebound_force, value: 10468.3 N, tolerance: 0.02 %}
  - {key: d06.sine_1mm_3Hz.peak_compression_force, value: 13640.08 N, tolerance: 0.02 %}
  - {key: d06.sine_1mm_4Hz.peak_rebound_force, value: 13823.47 N, tolerance: 0.02 %}
  - {key: d06.sine_1mm_4Hz.peak_compression_force, value: 19358.02 N, tolerance: 0.02 %}
  - {key: d06.sine_1mm_5Hz.peak_rebound_force, value: 16725.86 N, tolerance: 0.02 %}
  - {key: d06.sine_1mm_5Hz.peak_compression_force, value: 24382.24 N, tolerance: 0.02 %}
  - {key: d06.sine_1mm_6Hz.peak_rebound_force, value: 19093.85 N, tolerance: 0.02 %}
  - {key: d06.sine_1mm_6Hz.peak_compression_force, value: 28514.87 N, tolerance: 0.02 %}
  - {key: d06.sine_5mm_0.2Hz.peak_rebound_force, value: 2460.474 N, tolerance: 0.02 %}
  - {key: d06.sine_5mm_0.2Hz.peak_compression_force, value: 3022.075 N, tolerance: 0.02 %}
  - {key: d06.sine_5mm_0.3Hz.peak_rebound_force, value: 5030.02 N, tolerance: 0.02 %}
  - {key: d06.sine_5mm_0.3Hz.peak_compression_force, value: 5584.687 N, tolerance: 0.02 %}
  - {key: d06.sine_5mm_0.4Hz.peak_rebound_force, value: 8370.02 N, tolerance: 0.02 %}
  - {key: d06.sine_5mm_0.4Hz.peak_compression_force, value: 8944.817 N, tolerance: 0.02 %}
  - {key: d06.sine_5mm_0.5Hz.peak_rebound_force, value: 12310.33 N, tolerance: 0.02 %}
  - {key: d06.sine_5mm_0.5Hz.peak_compression_force, value: 13093.2 N, tolerance: 0.02 %}
