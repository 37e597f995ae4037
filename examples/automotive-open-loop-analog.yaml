# yaml-language-server: $schema=../schemas/cvgspec.schema.json
#
# Automotive/industrial MEMS Coriolis vibratory gyro, open-loop operation, ratio-free analog voltage
# output on a 5 V supply. A single-axis silicon tuning-fork device in a ceramic cavity package, for
# vehicle dynamics control and rollover detection. The figures are of the order of published automotive
# analog MEMS gyro datasheets (±300 °/s, (°/s)/V scale factor, bias instability of tens of °/h, ARW of
# a few tenths of °/√h, −40 °C to 85 °C); they are this example's own, not copied from any one product.
#
# Design arithmetic the values below follow (so that `check` finds them mutually consistent):
# - output capacity: 6.667 mV/(°/s) = 150 (°/s)/V, so ±300 °/s swings ±2.0 V about the 2.5 V null,
#   0.5 V to 4.5 V, inside the 0.25 V to 4.75 V output swing (12 % headroom each side);
# - scale factor tolerance ±3 % is the total budget: temperature 15 000 ppm + linearity 3000 ppm +
#   asymmetry 3000 ppm + repeatability 3000 ppm + stability 2000 ppm = 2.6 %;
# - bias ±360 °/h (0.1 °/s) includes the temperature sensitivity 4 (°/h)/°C over ±62.5 °C about
#   22.5 °C (±250 °/h); the run-to-run repeatability is 250 °/h (1σ) over ten runs, because a gyro at
#   the K limit of 50 (°/h)/√h wanders by K·√(T/3) ≈ 80 °/h within each 8 h run (check --simulate);
# - the Allan-variance minimum (bias instability 15 °/h) of this gyro sits near τ ≈ 20–100 s; an 8 h
#   static record gives ≥ 280 independent clusters at 100 s (≈ 4 % ADEV confidence);
# - open loop: the sense mode is separated from the drive by 1.2 kHz (mode split) and the output is
#   filtered at 50 Hz; the vibration sensitivities at the drive, pickoff and difference frequencies
#   of 5.3.3.1.2 g) to i) therefore apply;
# - sense-mode Q of 2000 at 15.0 kHz gives a ring-down time constant Q/(π f) ≈ 42 ms; run-down time
#   is not a requirement for this design (5.3.8 marked not applicable).
document:
  application: inertial measurement unit
  model_number: AR-300A, part number 300-0300-02, change letter C
  specification_number: CVG-AUT-0300
  manufacturer: Example Inertial Sensors Ltd.
  title: Automotive MEMS Coriolis vibratory gyro, open loop, analog output, ±300 °/s
  revision: C
  date: 2026-12-13
gyro:
  resonator_structure: >-
    Single-crystal silicon double tuning fork, in-plane electrostatic comb drive and capacitive
    out-of-plane sense, vacuum-capped at wafer level, with an analog ASIC that demodulates the open-loop
    sense signal and drives a ratio-free voltage output.
  mode: open-loop
  output: analog
documents:
  specifications:
    industry:
      list:
        - number: AEC-Q100
          title: Failure mechanism based stress test qualification for integrated circuits
          date: 2014-09-11
          revision: H
        - number: ISO 16750-3
          title: Road vehicles, environmental conditions and testing for electrical and electronic equipment, mechanical loads
          date: 2023-03-01
          revision: "2023"
    company:
      list:
        - number: EIS-PS-0102
          title: Process specification, hermetic ceramic packages
          date: 2025-03-01
          revision: C
  standards:
    government:
      list:
        - number: MIL-STD-883
          title: Test method standard, microcircuits
          date: 2019-09-16
          revision: L
    industry:
      list:
        - number: IEEE Std 528
          title: IEEE Standard for Inertial Sensor Terminology
          date: 2019-09-05
          revision: "2019"
        - number: AEC-Q100-002
          title: Human body model electrostatic discharge test
          date: 2013-09-18
          revision: E
        - number: CISPR 25
          title: Vehicles, boats and internal combustion engines, radio disturbance characteristics for the protection of on-board receivers
          date: 2021-08-01
          revision: "5.0"
        - number: ISO 11452-2
          title: Road vehicles, component test methods for electrical disturbances from narrowband radiated electromagnetic energy, absorber-lined shielded enclosure
          date: 2019-01-01
          revision: "2019"
        - number: IEC 60068-2
          title: Environmental testing, part 2, tests
          date: 2013-01-01
          revision: "2013"
        - number: IEC 61709
          title: Electric components, reliability, reference conditions for failure rates and stress models for conversion
          date: 2017-02-01
          revision: "2017"
    company:
      list:
        - number: EIS-QS-0001
          title: Quality system manual
          date: 2024-06-01
          revision: F
  drawings:
    company:
      list:
        - number: EIS-ICD-0300
          title: Interface control drawing, AR-300A
          date: 2026-09-20
          revision: C
        - number: EIS-OD-0300
          title: Outline drawing, AR-300A
          date: 2026-09-20
          revision: C
requirements:
  general:
    precedence:
      remarks: The purchase agreement governs, then this specification, then the documents of clause 4.
    deliverables:
      remarks: >-
        Each lot is delivered with a certificate of conformance and the lot's acceptance statistics of
        null (bias), scale factor and noise; per-gyro data are kept by the manufacturer for 15 years.
    other:
      remarks: Production part approval (PPAP) level 3 applies before series delivery.
  performance:
    exceptions_clause: 5.6.3.1
  input_rate_limits:
    ranges:
      - positive: 300 deg/s
        negative: -300 deg/s
  scale_factor:
    ranges:
      - nominal: 150 (deg/s)/V ± 3 %
    errors:
      linearity:
        of_full_scale: 0.3 %
        statistic: maximum
      asymmetry:
        limit: 0.3 %
      repeatability:
        limit: 0.3 %
        statistic: 1-sigma
        conditions: power-off of at least 12 h, one temperature cycle over the operating range and a remount on the rate table between periods
      stability:
        limit: 0.2 %
        statistic: maximum-spread
        period: 2 h
      hysteresis:
        temperature:
          limit: 1000 ppm
          range: -40 .. 85 degC
        rate:
          limit: 500 ppm
          input_range: 300 deg/s
      other:
        remarks: None beyond 5.3.2.1.1 to 5.3.2.1.5.
    sensitivities:
      temperature:
        limit: 15000 ppm
        reference_temperature: 22.5 degC
        range: -40 .. 85 degC
      acceleration:
        limit: 1000 ppm
        acceleration: 49 m/s^2
      other:
        remarks: Supply voltage sensitivity below 0.5 %/V over 4.75 V to 5.25 V.
  drift_rate:
    systematic:
      compensation: internal
    bias:
      limit: 360 deg/h
      sign: plus-minus
      trend:
        limit: 5 (deg/h)/h
        period: 2 h
      repeatability:
        limit: 250 deg/h
        statistic: 1-sigma
        conditions: power-off of at least 12 h and a remount on the test fixture between runs; ten runs over at least five days
    environmental:
      acceleration:
        limit: 100 deg/h
        acceleration: 49 m/s^2
      temperature:
        limit: 4 (deg/h)/degC
      temperature_gradient:
        limit: 50 (deg/h)/(degC/m)
      temperature_ramp:
        applicable: false
        reason: >-
          Not stated: 12.11.4.3.2 divides the largest bias change over the 12.11.3.3.2 ramp by the
          ramp rate, which charges the static sensitivity of 5.3.3.1.2.b to it, DT·ΔT/Ṫ =
          4 (deg/h)/degC × 125 °C / (2 °C/min) = 15000 (deg/h)/(degC/s), 8.3 times a limit of 1800 (cvgspec check --simulate); the bias budget of 5.3.3.1.1 bounds the ramp
          effects instead.
      temperature_hysteresis:
        range: -40 .. 85 degC
        limit: 40 deg/h
      coning:
        limit: 100 (deg/h)/(g^2/Hz)
      difference_frequency:
        limit: 500 (deg/h)/(g^2/Hz)
      drive_frequency:
        limit: 200 (deg/h)/(g^2/Hz)
      pickoff_frequency:
        limit: 200 (deg/h)/(g^2/Hz)
      eigenfrequencies:
        limit: 100 (deg/h)/(g^2/Hz)
      cross_axis:
        limit: 100 (deg/h)/(g^2/Hz)
      pickoff_asymmetry:
        # Only the open-loop half applies to an open-loop gyro; the whole-angle half stays empty.
        open_loop:
          limit: 0.5 (deg/sqrt(h))/(g/sqrt(Hz))
          frequency_range: 20 .. 2000 Hz
      other:
        remarks: Supply ripple of 50 mV peak-to-peak, 1 Hz to 100 kHz, shall not change the bias by more than 20 deg/h.
    random:
      angle_random_walk:
        limit: 0.4 deg/sqrt(h)
      bias_instability:
        limit: 15 deg/h
      rate_random_walk:
        limit: 50 (deg/h)/sqrt(h)
      ramp:
        applicable: false
        reason: >-
          Not stated: with K at its limit, rate random walk hides a ramp of 5 (deg/h)/h at every cluster
          time of the 8 h drift run, so 12.11 could not verify it (cvgspec check --simulate found
          devices at twice such a limit passing); slow drift is bounded by the bias trend of 5.3.3.1.1.
      quantization:
        applicable: false
        reason: The output is an analog voltage; there is no quantization in the gyro.
      markov:
        applicable: false
        reason: No correlated noise term is specified; the Allan-variance fit uses N, B, K and R only.
  input_axis_alignment:
    misalignment:
      limit: 17000 urad
    repeatability:
      limit: 1000 urad
      statistic: maximum-spread
      conditions: removal from and remounting on the fixture, with a power cycle, between runs
    sensitivities:
      remarks: No alignment sensitivity is specified beyond 5.3.4.1, which holds over -40 degC to 85 degC.
  operating_temperature:
    applicable: false
    reason: The gyro is not temperature controlled; its operating range is given in 5.6.4.4.
  activation_time:
    turn_on:
      accuracy: 3 deg/s
      input_rate: 0 deg/s
      time: 0.05 s
    warm_up:
      time: 1 s
  angle_storage:
    applicable: false
    reason: >-
      Open-loop operation: the Coriolis response is read, not rebalanced, and the output carries rate
      only; no angle is stored in the resonator that an over-range or power interruption could lose.
  run_down_time:
    applicable: false
    reason: >-
      The ring-down of this low-Q resonator (about 42 ms) is not used as a hermeticity or built-in test
      measure in this design.
  polarities:
    input_axis:
      drawing: drawing EIS-OD-0300, figure 1
    output_signals:
      drawing: drawing EIS-ICD-0300, figure 2
  mechanical_isolation:
    remarks: >-
      No isolator is required on a rigid module board; the vibration the gyro emits at its 15 kHz drive
      is below 0.05 g at the mounting surface (verified with the generated-fields tests of 6.6.16).
  transfer_function:
    figure: drawing EIS-ICD-0300, figure 4
  reference_constants:
    drive_frequency:
      nominal: 15000 Hz
    sense_frequency:
      nominal: 16200 Hz
    other_resonances:
      list:
        - frequency: 9500 Hz
        - frequency: 24000 Hz
    pickoff_orientation:
      angle: 90 deg
  mechanical:
    exterior_surface:
      remarks: Ceramic leadless package, solderable gold pads, no cracks, chips or foreign material.
    outline:
      drawing: drawing EIS-OD-0300, figure 1
    axes:
      index: notch
      drawing: drawing EIS-OD-0300, figure 2
    weight:
      value: 1.2 g ± 0.1 g
    seal:
      leak_rate: 5e-8 cm^3/s
      pressure: 4e5 Pa ± 2e4 Pa
      temperature: 25 degC ± 5 degC
      duration: 60 min
    identification:
      drawing: drawing EIS-OD-0300, figure 3
      axes_marking: drawing EIS-OD-0300, figure 2
    acoustic_noise:
      standard: IEC 60068-2 (no audible emission; drive frequency above 15 kHz)
  electrical:
    schematic:
      remarks: Pin functions (VDD, GND, RATE, TEMP, ST1, ST2, 2.5 V reference) per drawing EIS-ICD-0300.
    impedances:
      value: 200 ohm
    input_power:
      limit: 0.05 W
    test_points:
      remarks: Self-test inputs ST1 and ST2 and the 2.5 V reference output.
    grounding:
      remarks: Lid and die attach on the single GND pin; no separate chassis return.
    output_signals:
      remarks: >-
        One analog rate voltage on RATE, ratio-free, 2.5 V at zero rate, with a self-test input ST1.
        The gyro has no pulse-type output, so the Figure 2 wave shape has no value to state.
    temperature_sensors:
      output: 2.5 V ± 0.5 V
      self_heating: 0.2 degC
      scale_factor_sign: positive
      scale_factor: 0.009 V/degC ± 0.0005 V/degC
    insulation_resistance:
      minimum: 100 Mohm
      voltage: 50 V ± 5 V
      duration: 60 s ± 5 s
    dielectric_strength:
      leakage_current: 1000 nA
      voltage: 100 V ± 5 V
      frequency: 50 Hz
      duration: 60 s ± 5 s
    electromagnetic_interference:
      standard: CISPR 25 class 5 (emissions) and ISO 11452-2, 200 V/m (immunity)
    esd:
      standard: AEC-Q100-002
      level: 2000 V
      model: human-body-model
  environmental:
    storage:
      remarks: Levels marked storage in 5.6.4.
    transport:
      remarks: Levels marked transport in 5.6.4, packaged per clause 7.
    operation:
      operating:
        degraded_environments: mechanical shock of 5.6.4.2 operating level (output may saturate for 2 ms)
      survival_operating:
        remarks: Levels marked survival-operating in 5.6.4.
      survival_non_operating:
        remarks: Levels marked survival-non-operating in 5.6.4.
    environments:
      vibration:
        linear:
          levels:
            - applies_to: operating
              displacement: 0.15 cm
              displacement_band: 10 .. 57 Hz
              acceleration: 98.1 m/s^2
              acceleration_band: 57 .. 2000 Hz
              sweep_rate: 1 min
              exposure: 240 min
            - applies_to: survival-non-operating
              displacement: 0.15 cm
              displacement_band: 20 .. 80 Hz
              acceleration: 196 m/s^2
              acceleration_band: 80 .. 2000 Hz
              sweep_rate: 1 min
              exposure: 240 min
        angular:
          levels:
            - applies_to: operating
              acceleration: 500 rad/s^2
              band: 10 .. 200 Hz
              sweep_rate: 2 min
              exposure: 20 min
      mechanical_shock:
        levels:
          - applies_to: operating
            peak: 490 m/s^2
            wave_shape: half-sine
            duration: 11 ms
            count: 3
          - applies_to: survival-non-operating
            peak: 14700 m/s^2
            wave_shape: half-sine
            duration: 0.5 ms
            count: 5
      acceleration:
        linear:
          levels:
            - applies_to: operating
              acceleration: 49 m/s^2
              exposure: 5 min
        angular:
          levels:
            - applies_to: operating
              acceleration: 50 rad/s^2
              exposure: 1 min
      temperature:
        levels:
          - applies_to: operating
            range: -40 .. 85 degC
          - applies_to: storage
            range: -55 .. 125 degC
      thermal_shock:
        levels:
          - applies_to: survival-non-operating
            range: -55 .. 125 degC
            transition: 20 s
      thermal_radiation:
        applicable: false
        reason: The gyro is mounted on a board inside a closed electronic control unit.
      pressure:
        levels:
          - applies_to: operating
            range: 54000 .. 106000 Pa
      acoustic_noise:
        applicable: false
        reason: The vehicle acoustic environment is covered by the vibration levels of 5.6.4.1.
      humidity:
        levels:
          - applies_to: operating
            relative_humidity: 85 %
            temperature: 85 degC
            duration: 1000 h
      air_currents:
        applicable: false
        reason: The gyro is enclosed in an electronic control unit.
      fungus:
        applicable: false
        reason: The package and its materials are fungus-inert.
      salt_spray:
        applicable: false
        reason: The electronic control unit housing carries the salt-spray requirement.
      nuclear_radiation:
        applicable: false
        reason: No radiation environment is specified for automotive use.
      magnetic_fields:
        levels:
          - applies_to: operating
            field: 2 mT
            exposure: 60 s
      electromagnetic_fields:
        levels:
          - applies_to: operating
            standard: ISO 11452-2, 200 V/m, 200 MHz to 3.2 GHz
      sand_and_dust:
        applicable: false
        reason: The gyro is enclosed in an electronic control unit.
      solar_radiation:
        applicable: false
        reason: The gyro is enclosed in an electronic control unit.
      rain:
        applicable: false
        reason: The gyro is enclosed in an electronic control unit.
  life:
    non_operating:
      storage: 5 years
      dormant: 2 years
    operating:
      duration: 15000 h
      start_cycles: 100000
  reliability:
    program:
      standard: IEC 61709
    mtbf:
      minimum: 1000000 h
quality:
  classification:
    remarks: Acceptance, qualification and reliability tests per 6.2, 6.3 and 6.4.
  acceptance:
    individual:
      remarks: >-
        Every gyro passes the acceptance tests of 6.6 marked acceptance below, at room temperature and
        at the two temperature extremes, after the 6.4.1 burn-in.
    sampling:
      plans:
        remarks: Lot sampling to ANSI/ASQ Z1.4, general inspection level II, AQL 0.065, for the sample tests.
      sample_tests:
        remarks: The tests of 6.6 marked sample below run on the gyros of each lot's sample.
      rejection:
        remarks: A lot whose sample fails is screened 100 % for the failed test, then resampled once.
      defects:
        remarks: >-
          The manufacturer advises the procuring organization within 24 hours of any defect found that
          may affect gyros already delivered (8D process).
  qualification:
    samples:
      count: 77
    tests:
      remarks: The qualification tests of 6.6 marked qualification below, on 77 gyros from three lots (AEC-Q100).
  reliability:
    burn_in:
      duration: 24 h
    # Zero-failure demonstration of the 1 000 000 h MTBF at 60 % confidence needs
    # ln(1/0.40) × 1 000 000 h = 916 291 h of combined operation: 240 units × 4000 h = 960 000 h.
    demonstration:
      units: 240
      hours_each: 4000 h
      total_hours: 960000 h
  conditions:
    remarks: Clause 11 applies to every test unless the test states otherwise.
delivery:
  preservation_and_packaging: Tape and reel in a sealed moisture-barrier bag with desiccant, moisture sensitivity level 3.
  packing: Reels in a corrugated carton, 3000 gyros per reel.
  marking: Part number, date code, lot number, quantity, MSL and ESD labels on each bag and carton.
notes:
  intended_use:
    description: Yaw-rate and roll-rate sensor of vehicle dynamics control and rollover detection units.
  ordering_data:
    specification: CVG-AUT-0300 revision C, 2026-12-13
    packaging_level: Commercial tape and reel
    shipment: Road or sea freight
    sampling_tests: "yes"
    preproduction_samples: 77
    data_package: Certificate of conformance per lot; PPAP file; qualification report.
  model_equation:
    form: analog
conditions:
  ambient:
    atmosphere:
      pressure:
        value: 101300 Pa ± 5000 Pa
      temperature:
        value: 23 degC ± 5 degC
      relative_humidity:
        range: 20 .. 80 %
    magnetic_field:
      limit: 0.1 mT
    radiation:
      remarks: Normal laboratory background only.
    seismic:
      tilt:
        limit: 100 urad
      linear_vibration:
        limit: 0.01 g
        band: 1 .. 1000 Hz
      angular_vibration:
        limit: 0.01 rad/s^2
        band: 1 .. 1000 Hz
  installation:
    thermal:
      rate_limit: 0.5 degC/min
    mechanical:
      alignment: 500 urad
  electrical:
    input_excitation:
      remarks: 5.00 V ± 0.05 V dc from a source below 0.5 ohm, ripple below 20 mV peak-to-peak.
    output_signals:
      remarks: RATE and TEMP loaded with 100 kohm and 1 nF, read by a 24-bit data acquisition system at 1000 Hz.
    connections:
      schematic: drawing EIS-ICD-0300, figure 5
  turn_on:
    sequence: Apply 5 V; wait 50 ms; check the self-test response; start recording.
  turn_off:
    sequence: Stop recording; remove 5 V.
  equipment:
    general:
      remarks: Test equipment accuracy at least four times better than the quantity measured.
    operating:
      list: 5 V laboratory supply, 24-bit data acquisition system sampling at 1000 Hz, test computer.
    test:
      list: Single-axis rate table with thermal chamber (rate accuracy 100 ppm), tilt fixture, vibration shaker.
    software:
      list: EIS TestLab 4.2 for acquisition and Allan-variance reduction.
tests:
  examination_mechanical:
    classes: [acceptance]
  examination_electrical:
    classes: [acceptance]
    insulation_resistance:
      classes: [acceptance]
      setup:
        voltage: 50 V ± 5 V
        duration: 60 s ± 5 s
    impedances:
      classes: [acceptance]
      setup:
        duration: 10 s ± 1 s
    dielectric_strength:
      classes: [qualification]
      setup:
        voltage: 100 V ± 5 V
        frequency: 50 Hz
        ramp_rate: 50 V/s
        duration: 60 s
  leak:
    classes: [sample]
    setup:
      pressure: 4e5 Pa ± 2e4 Pa
      temperature: 25 degC ± 5 degC
  input_power:
    classes: [acceptance]
  turn_on_time:
    classes: [acceptance]
    setup:
      alignment: 5 mrad
      table_rate: 0 rad/s
    results:
      rate_tolerance: 0.05236 rad/s
  warm_up_time:
    classes: [acceptance]
    setup:
      starting_conditions: Gyro unpowered and soaked for 1 h at the ambient temperature of 11.1.1.1.2.
      starting_sequence: Turn-on procedure of 11.1.4.
      duration: 60 s
  polarity:
    classes: [acceptance]
    setup:
      table_rate: 0.175 rad/s
  operating_temperature_series:
    classes: [qualification]
    temperature_sensor:
      classes: [qualification]
      setup:
        stabilization: 1 h
        temperatures:
          - -40 degC ± 1 degC
          - 22.5 degC ± 1 degC
          - 85 degC ± 1 degC
        sensor_power: 0.0005 W
  scale_factor_series:
    classes: [acceptance]
    scale_factor:
      classes: [acceptance]
    errors:
      classes: [acceptance]
      asymmetry:
        classes: [acceptance]
      linearity:
        classes: [acceptance]
      repeatability:
        classes: [sample]
      stability:
        classes: [qualification]
      hysteresis:
        classes: [qualification]
    sensitivities:
      classes: [qualification]
      temperature:
        classes: [acceptance]
        setup:
          temperatures:
            - -40 degC ± 2 degC
            - 22.5 degC ± 2 degC
            - 85 degC ± 2 degC
          dwell: 0.5 h
      acceleration:
        classes: [qualification]
        setup:
          tilts:
            - 0 deg
            - 90 deg
            - 180 deg
          tilt_tolerance: 5 mrad
      other:
        classes: [qualification]
    setup:
      table_vertical: 0.5 mrad
      alignment: 5 mrad
      rates:
        - {input_rate: 300 deg/s, direction: positive, revolutions: 50, measurements: 5}
        - {input_rate: 150 deg/s, direction: positive, revolutions: 25, measurements: 5}
        - {input_rate: 50 deg/s, direction: positive, revolutions: 10, measurements: 5}
        - {input_rate: 10 deg/s, direction: positive, revolutions: 2, measurements: 5}
        - {input_rate: 10 deg/s, direction: negative, revolutions: 2, measurements: 5}
        - {input_rate: 50 deg/s, direction: negative, revolutions: 10, measurements: 5}
        - {input_rate: 150 deg/s, direction: negative, revolutions: 25, measurements: 5}
        - {input_rate: 300 deg/s, direction: negative, revolutions: 50, measurements: 5}
  input_rate_limits:
    classes: [acceptance]
  drift_rate_series:
    classes: [acceptance]
    bias:
      classes: [acceptance]
      repeatability:
        classes: [sample]
        setup:
          repetitions: 10
      sensitivities:
        classes: [acceptance]
        setup:
          temperature:
            first: 22.5 degC ± 2 degC
            additional:
              - -40 degC ± 2 degC
              - 85 degC ± 2 degC
          # 5.3.3.1.2 d) is not stated, so a release does not need this ramp; it is the run whose
          # reduction the reason of 5.3.3.1.2 d) computes, and `simulate --scene temperature` runs it.
          ramp:
            stabilization: 30 min
            start: -40 degC ± 2 degC
            end: 85 degC
            rate: 2 degC/min
    measurement_noise:
      classes: [qualification]
    random_drift:
      classes: [acceptance]
      angle_random_walk:
        classes: [acceptance]
      bias_instability:
        classes: [sample]
      rate_random_walk:
        classes: [qualification]
    setup:
      axis: ira
      orientation: vertical
      alignment: 5 mrad
      duration: 8 h
      sample_interval: 0.01 s
  alignment_series:
    classes: [acceptance]
    misalignment:
      classes: [acceptance]
    repeatability:
      classes: [qualification]
      setup:
        repetitions: 10
    sensitivities:
      classes: [qualification]
    setup:
      # each 12.12.3.2 repetition remounts the gyro: 0.5 mrad of perpendicularity would scatter the
      # angles by 0.29 mrad (1σ) against the 1 mrad spread of 5.3.4.2 (check --simulate found r > 2)
      alignment: 0.1 mrad
      table_rate: 1.745 rad/s ± 0.0017 rad/s
      revolutions: 10
      rate_match: 0.0002 rad/s
  transfer_function:
    classes: [qualification]
    setup:
      alignment: 5 mrad
  generated_fields:
    classes: [qualification]
    electromagnetic_interference:
      classes: [qualification]
      purpose: Shows the emissions and immunity of 5.5.10.
      equipment: Absorber-lined shielded enclosure, receivers and field generators per CISPR 25 and ISO 11452-2.
      setup:
        procedure: CISPR 25 radiated and conducted emissions; ISO 11452-2 radiated immunity, output logged.
    acoustic_noise:
      classes: [qualification]
      purpose: Shows the acoustic emission of 5.4.7.
      equipment: Anechoic chamber and calibrated microphone.
      setup:
        procedure: Microphone at 10 cm from the package, gyro operating at rest; level recorded 20 Hz to 20 kHz.
  environment:
    classes: [qualification]
    temperature:
      classes: [qualification]
      purpose: Shows operation over the 5.6.4.4 temperature range and survival of the storage range.
      equipment: Thermal chamber with rate-table slip rings.
      setup:
        procedure: AEC-Q100 high-temperature operating life and temperature cycling, then the acceptance tests.
    mechanical_shock:
      classes: [qualification]
      purpose: Shows the 5.6.4.2 shock levels.
      equipment: Drop shock machine with accelerometer.
      setup:
        procedure: MIL-STD-883L method 2002, condition B, five shocks in each direction of each axis.
    thermal_shock:
      classes: [qualification]
      purpose: Shows survival of the 5.6.4.5 thermal shock.
      equipment: Two-zone thermal shock chamber.
      setup:
        procedure: IEC 60068-2-14 test Na, -55 degC to 125 degC, 100 cycles, non-operating.
    vibration:
      classes: [qualification]
      purpose: Shows the 5.6.4.1 vibration levels.
      equipment: Electrodynamic shaker and angular vibration table.
      setup:
        procedure: Sinusoidal sweeps of 5.6.4.1, then the open-loop vibration sensitivities of 5.3.3.1.2.
      linear:
        classes: [qualification]
        purpose: Shows the 5.6.4.1.1 linear vibration levels.
        equipment: Electrodynamic shaker.
        setup:
          procedure: ISO 16750-3, passenger car, sprung masses, each axis, gyro operating and output logged.
      angular:
        classes: [qualification]
        purpose: Shows the 5.6.4.1.2 angular vibration levels.
        equipment: Angular vibration table.
        setup:
          procedure: Sinusoidal sweep of 5.6.4.1.2 about the input axis, gyro operating.
    acceleration:
      classes: [qualification]
      purpose: Shows the 5.6.4.3 sustained accelerations.
      equipment: Centrifuge with slip rings.
      setup:
        procedure: Each axis and direction for the exposure of 5.6.4.3.
      linear:
        classes: [qualification]
        purpose: Shows the 5.6.4.3.1 linear acceleration.
        equipment: Centrifuge.
        setup:
          procedure: 5 g along each axis for 5 min, gyro operating.
      angular:
        classes: [qualification]
        purpose: Shows the 5.6.4.3.2 angular acceleration.
        equipment: Rate table with programmable acceleration.
        setup:
          procedure: Ramp about the input axis at the level of 5.6.4.3.2.
    humidity:
      classes: [qualification]
      purpose: Shows operation under the 5.6.4.9 damp heat.
      equipment: Humidity chamber.
      setup:
        procedure: JESD22-A101 (85 degC, 85 % RH, 1000 h, biased), then the acceptance tests.
    pressure:
      classes: [qualification]
      purpose: Shows operation over the 5.6.4.7 pressure range.
      equipment: Altitude chamber.
      setup:
        procedure: IEC 60068-2-13, 54 kPa, gyro operating.
    magnetic_fields:
      classes: [qualification]
      purpose: Shows the 5.6.4.14 magnetic field tolerance.
      equipment: Helmholtz coil.
      setup:
        procedure: 2 mT along each axis for 60 s, bias recorded.
    electromagnetic_fields:
      classes: [qualification]
      purpose: Shows the 5.6.4.15 field tolerance and the 5.5.11 ESD immunity.
      equipment: EMC chamber and ESD simulator.
      setup:
        procedure: ISO 11452-2 at 200 V/m; ESD per AEC-Q100-002 at 2000 V human body model.
  life:
    classes: [qualification]
    non_operating:
      classes: [qualification]
      setup:
        storage_period: 3 months
        dormant_period: 3 months
    operating:
      classes: [qualification]
      setup:
        check_interval: 168 h
        duration: 2 months
  reliability:
    classes: [reliability]
additional:
  tests:
    - id: T-1
      title: Angle random walk under broadband vibration
      procedure: >-
        Mount the operating gyro on the shaker; apply flat random vibration of 0.01 g^2/Hz, 20 Hz to
        2000 Hz, along each axis in turn for 30 min; record the output at 1000 Hz and compute the angle
        random walk coefficient of 12.11.4.1.2 with and without vibration. The increase divided by the
        vibration amplitude spectral density (0.1 g/sqrt(Hz)) shall meet 5.3.3.1.2.l.
      verifies: ["5.3.3.1.2.l"]
      classes: [qualification]
project:
  quality_factor: 2000
  bandwidth: 50 Hz
  bandwidth_definition: minus-3-db-gain
  output_swing: 0.25 .. 4.75 V
  # The rate at which the test station samples the analog output (the drift and bench simulations
  # take their sample interval from it).
  data_rate: 1000 Hz
  latitude: 48.8 deg
  table_rate_accuracy: 100 ppm
  fixture_alignment: 100 arcsec
  reliability_confidence: 60 %
