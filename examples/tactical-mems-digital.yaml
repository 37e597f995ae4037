# yaml-language-server: $schema=../schemas/cvgspec.schema.json
#
# Tactical-grade MEMS Coriolis vibratory gyro, force-rebalance (closed-loop) operation, digital output.
# A single-axis silicon tuning-fork/ring device in a hermetic ceramic package with its ASIC, delivering a
# 24-bit rate word over SPI at 2000 Hz. The figures are of the order of published tactical MEMS
# datasheets (input range ±490 °/s, bias instability below 1 °/h, ARW 0.15 °/√h); they are this
# example's own, not copied from any one product.
#
# Design arithmetic the values below follow (so that `check` finds them mutually consistent):
# - output capacity: 24-bit signed word, 2^23 - 1 = 8 388 607 LSB × 0.25 (°/h)/LSB = 2 097 152 °/h
#   = 582.5 °/s, which covers the ±490 °/s input range with 19 % headroom;
# - scale factor tolerance ±0.3 % (3000 ppm) is the total budget: temperature 1500 ppm + linearity
#   300 ppm + asymmetry 200 ppm + repeatability 300 ppm + stability 200 ppm + ageing margin;
# - bias ±25 °/h includes the residual temperature sensitivity 0.25 (°/h)/°C over ±62.5 °C about
#   22.5 °C (±15.6 °/h) and run-to-run repeatability 15 °/h (1σ, ten runs); a gyro at the K limit of
#   3 (°/h)/√h wanders by K·√(T/3) ≈ 6 °/h within each 12 h run, so `check --simulate` cannot tell
#   tighter bias, repeatability or temperature limits from twice their value;
# - the Allan-variance minimum (bias instability 0.8 °/h) of a MEMS gyro sits near τ ≈ 100–500 s; a
#   12 h static record gives ≥ 80 independent clusters at 500 s (≈ 8 % ADEV confidence);
# - quantization: one LSB per 0.5 ms sample is 0.25 °/h × 0.5 ms = 1.25e-4″, Q = LSB/√12 ≈ 3.6e-5″;
#   the ASIC's ΣΔ rate loop adds about 0.05″, which angle random walk hides wherever 3Q²/τ² < N²/τ,
#   i.e. above τ = 3Q²/N² ≈ 0.1 ms, so no Q limit is stated (the drift test could not verify it);
# - rate ramp: with K = 3 (°/h)/√h, R²τ²/2 stays below K²τ/3 up to τ = 2K²/(3R²) = 24 h for
#   R = 0.5 (°/h)/h, beyond what the 12 h run reaches, so no R limit is stated either;
# - sense-mode Q of 20 000 at 21.5 kHz gives a ring-down time constant Q/(π f) ≈ 0.30 s, above the
#   0.2 s run-down requirement.
document:
  application: inertial measurement unit
  model_number: TG-490D, part number 100-4900-01, change letter A
  specification_number: CVG-TAC-0490
  manufacturer: Example Inertial Sensors Ltd.
  title: Tactical-grade MEMS Coriolis vibratory gyro, digital output, ±490 °/s
  revision: A
  date: 2026-12-13
gyro:
  resonator_structure: >-
    Single-crystal silicon ring resonator, n = 2 wine-glass modes, electrostatic drive and
    capacitive pickoff, vacuum-sealed at wafer level, with a mixed-signal ASIC closing the
    force-rebalance loop on the sense mode.
  mode: force-rebalance
  output: digital
documents:
  specifications:
    industry:
      list:
        - number: AEC-Q100
          title: Failure mechanism based stress test qualification for integrated circuits
          date: 2014-09-11
          revision: H
    company:
      list:
        - number: EIS-PS-0102
          title: Process specification, hermetic ceramic packages
          date: 2025-03-01
          revision: C
  standards:
    government:
      list:
        - number: MIL-STD-810
          title: Environmental engineering considerations and laboratory tests
          date: 2019-01-31
          revision: H
        - number: MIL-STD-461
          title: Requirements for the control of electromagnetic interference characteristics of subsystems and equipment
          date: 2015-12-10
          revision: G
        - number: MIL-STD-883
          title: Test method standard, microcircuits
          date: 2019-09-16
          revision: L
        - number: MIL-HDBK-217
          title: Reliability prediction of electronic equipment
          date: 1995-02-28
          revision: F notice 2
    industry:
      list:
        - number: IEEE Std 528
          title: IEEE Standard for Inertial Sensor Terminology
          date: 2019-09-05
          revision: "2019"
        - number: ANSI/ESDA/JEDEC JS-001
          title: Electrostatic discharge sensitivity testing, human body model
          date: 2017-05-01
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
        - number: EIS-ICD-4900
          title: Interface control drawing, TG-490D
          date: 2026-11-02
          revision: B
        - number: EIS-OD-4900
          title: Outline drawing, TG-490D
          date: 2026-11-02
          revision: B
  other:
    list:
      - number: EIS-AN-117
        title: Application note, SPI protocol and register map of the TG-490D
        date: 2026-10-15
        revision: A
requirements:
  general:
    precedence:
      remarks: >-
        The purchase order governs, then this specification, then the documents of clause 4.
    deliverables:
      remarks: >-
        Each gyro is delivered with its acceptance test data sheet: bias, scale factor, scale factor
        linearity, input axis misalignment and angle random walk measured per clause 6.2.1.
    other:
      remarks: >-
        The gyro carries no user calibration; the compensation coefficients are stored in its
        one-time-programmable memory at final test.
  performance:
    exceptions_clause: 5.6.3.1
  input_rate_limits:
    ranges:
      - positive: 490 deg/s
        negative: -490 deg/s
  scale_factor:
    ranges:
      - nominal: 0.25 (deg/h)/LSB ± 0.3 %
    errors:
      linearity:
        of_full_scale: 300 ppm
        statistic: maximum
      asymmetry:
        limit: 200 ppm
      repeatability:
        limit: 300 ppm
        statistic: 1-sigma
        conditions: power-off of at least 12 h, one temperature cycle over the operating range and a remount on the rate table between periods
      stability:
        limit: 200 ppm
        statistic: 1-sigma
        period: 12 h
      hysteresis:
        temperature:
          limit: 150 ppm
          range: -40 .. 85 degC
        rate:
          limit: 100 ppm
          input_range: 490 deg/s
      other:
        remarks: None beyond 5.3.2.1.1 to 5.3.2.1.5.
    sensitivities:
      temperature:
        limit: 1500 ppm
        reference_temperature: 22.5 degC
        range: -40 .. 85 degC
      acceleration:
        limit: 100 ppm
        acceleration: 98.1 m/s^2
      other:
        remarks: Supply voltage sensitivity below 200 ppm/V over 3.15 V to 3.45 V.
  drift_rate:
    systematic:
      compensation: internal
    bias:
      # As a datasheet states it: the ±25 °/h limit holds over the whole operating range of
      # 5.6.4.4 (the budget in the header), tested on every gyro; the typical figure is this
      # example's own, like its other figures.
      limit:
        maximum: 25 deg/h
        typical: 10 deg/h
        conditions:
          temperature: -40 .. 85 degC
        verification: test
        basis: production-test
      sign: plus-minus
      trend:
        limit: 0.5 (deg/h)/h
        period: 12 h
      repeatability:
        limit: 15 deg/h
        statistic: 1-sigma
        conditions: power-off of at least 12 h and a remount on the test fixture between runs; ten runs over at least five days
    environmental:
      acceleration:
        limit: 2 deg/h
        acceleration: 98.1 m/s^2
      temperature:
        limit: 0.25 (deg/h)/degC
      temperature_gradient:
        limit: 2 (deg/h)/(degC/m)
      temperature_ramp:
        applicable: false
        reason: >-
          Not stated: 12.11.4.3.2 divides the largest bias change over the 12.11.3.3.2 ramp by the
          ramp rate, which charges the static sensitivity of 5.3.3.1.2.b to it, DT·ΔT/Ṫ =
          0.25 (deg/h)/degC × 125 °C / (1 °C/min) = 1875 (deg/h)/(degC/s), 31 times a limit of 60 (cvgspec check --simulate); the bias budget of 5.3.3.1.1 bounds the ramp
          effects instead.
      temperature_hysteresis:
        range: -40 .. 85 degC
        limit: 2 deg/h
      coning:
        limit: 10 (deg/h)/(g^2/Hz)
      difference_frequency:
        applicable: false
        reason: The sense mode is force-rebalanced; the open-loop saturation mechanism does not exist.
      drive_frequency:
        applicable: false
        reason: Stated for open-loop gyros only; this gyro is force-rebalanced.
      pickoff_frequency:
        applicable: false
        reason: Stated for open-loop gyros only; this gyro is force-rebalanced.
      eigenfrequencies:
        limit: 10 (deg/h)/(g^2/Hz)
      cross_axis:
        limit: 5 (deg/h)/(g^2/Hz)
      pickoff_asymmetry:
        applicable: false
        reason: >-
          Stated for open-loop and whole-angle operation; in force-rebalance the pickoff is nulled,
          and broadband vibration is covered by 5.3.3.1.2.f and j.
      other:
        remarks: Supply ripple of 50 mV peak-to-peak, 1 Hz to 1 MHz, shall not change the bias by more than 1 deg/h.
    random:
      angle_random_walk:
        limit: 0.15 deg/sqrt(h)
      bias_instability:
        limit: 0.8 deg/h
      rate_random_walk:
        limit: 3 (deg/h)/sqrt(h)
      ramp:
        applicable: false
        reason: >-
          Not stated: with K at its limit, rate random walk hides a ramp of 0.5 (deg/h)/h at every cluster
          time of the 12 h drift run, so 12.11 could not verify it (cvgspec check --simulate found
          devices at twice such a limit passing); slow drift is bounded by the bias trend of 5.3.3.1.1.
      quantization:
        applicable: false
        reason: >-
          Not stated: the ΣΔ loop's quantization noise of about 0.05 arcsec lies under the angle random
          walk of 0.15 deg/sqrt(h) at every cluster time above 0.1 ms, so no drift run sampled at
          100 Hz (or at the 2000 Hz word rate) could verify it; the word's own quantization is far
          smaller (see the header).
      markov:
        applicable: false
        reason: No correlated noise term is specified; the Allan-variance fit uses N, B, K, R and Q only.
  input_axis_alignment:
    misalignment:
      limit: 1000 urad
    repeatability:
      limit: 100 urad
      statistic: 1-sigma
      conditions: removal from and remounting on the fixture, with a power cycle, between runs
    sensitivities:
      remarks: Misalignment change over -40 degC to 85 degC below 200 urad.
  operating_temperature:
    applicable: false
    reason: The gyro is not temperature controlled; its operating range is given in 5.6.4.4.
  activation_time:
    turn_on:
      accuracy: 1 deg/s
      input_rate: 0 deg/s
      time: 0.5 s
    warm_up:
      time: 60 s
  angle_storage:
    normal_operation:
      limit: 0.05 deg
    over_range:
      minimum: 0.5 deg
    power_interrupt:
      interruption: 5 ms
      limit: 1 deg
  run_down_time:
    minimum: 0.2 s
  polarities:
    input_axis:
      drawing: drawing EIS-OD-4900, figure 1
    output_signals:
      drawing: drawing EIS-ICD-4900, figure 3
  mechanical_isolation:
    remarks: >-
      No isolator is required: the gyro is hard-mounted, its anti-phase resonator rejects linear
      vibration, and the vibration it emits at the drive frequency is below 0.01 g at the mounting
      surface (verified with the generated-fields tests of 6.6.16).
  transfer_function:
    figure: drawing EIS-ICD-4900, figure 5
  reference_constants:
    drive_frequency:
      nominal: 21500 Hz
    sense_frequency:
      nominal: 21520 Hz
    other_resonances:
      list:
        - frequency: 14200 Hz
        - frequency: 33800 Hz
    pickoff_orientation:
      angle: 45 deg
  mechanical:
    exterior_surface:
      remarks: Ceramic package with gold-plated lids and pads, free of cracks, chips and foreign material.
    outline:
      drawing: drawing EIS-OD-4900, figure 1
    axes:
      index: notch
      drawing: drawing EIS-OD-4900, figure 2
    weight:
      value: 3.5 g ± 0.3 g
    seal:
      leak_rate: 1e-8 cm^3/s
      pressure: 4e5 Pa ± 2e4 Pa
      temperature: 25 degC ± 5 degC
      duration: 60 min
    identification:
      drawing: drawing EIS-OD-4900, figure 3
      axes_marking: drawing EIS-OD-4900, figure 2
    acoustic_noise:
      standard: MIL-STD-810H method 515.8
  electrical:
    schematic:
      remarks: Pin functions and test points per drawing EIS-ICD-4900.
    impedances:
      value: 10000 ohm
    input_power:
      limit: 0.2 W
    test_points:
      remarks: Drive amplitude and rebalance signals are readable through SPI diagnostic registers.
    grounding:
      remarks: Package lid tied to signal ground; no separate chassis return.
    output_signals:
      remarks: >-
        Rate words on a 3.3 V CMOS SPI bus at 2000 Hz, with a data-ready (DRDY) line. The output is a
        digital word, not a pulse-type signal, so the Figure 2 wave shape has no value to state.
    temperature_sensors:
      # Analog TEMP pin of the ASIC's band-gap sensor (also readable over SPI).
      output: 1.25 V ± 0.65 V
      self_heating: 0.5 degC
      scale_factor_sign: positive
      scale_factor: 0.005 V/degC ± 0.0002 V/degC
    insulation_resistance:
      minimum: 100 Mohm
      voltage: 50 V ± 5 V
      duration: 60 s ± 5 s
    dielectric_strength:
      leakage_current: 1000 nA
      voltage: 100 V ± 5 V
      frequency: 60 Hz
      duration: 60 s ± 5 s
    electromagnetic_interference:
      standard: MIL-STD-461G (CE102, CS101, CS114, RE102, RS103)
    esd:
      standard: ANSI/ESDA/JEDEC JS-001
      level: 2000 V
      model: human-body-model
  environmental:
    storage:
      remarks: Levels marked storage in 5.6.4.
    transport:
      remarks: Levels marked transport in 5.6.4, packaged per clause 7.
    operation:
      operating:
        degraded_environments: mechanical shock of 5.6.4.2 operating level (output may saturate for 1 ms)
      survival_operating:
        remarks: Levels marked survival-operating in 5.6.4.
      survival_non_operating:
        remarks: Levels marked survival-non-operating in 5.6.4.
    environments:
      vibration:
        linear:
          levels:
            - applies_to: operating
              displacement: 0.25 cm
              displacement_band: 5 .. 55 Hz
              acceleration: 98.1 m/s^2
              acceleration_band: 55 .. 2000 Hz
              sweep_rate: 1 min
              exposure: 30 min
            - applies_to: survival-non-operating
              displacement: 0.5 cm
              displacement_band: 5 .. 35 Hz
              acceleration: 196 m/s^2
              acceleration_band: 35 .. 2000 Hz
              sweep_rate: 1 min
              exposure: 60 min
        angular:
          levels:
            - applies_to: operating
              acceleration: 1000 rad/s^2
              band: 10 .. 500 Hz
              sweep_rate: 2 min
              exposure: 20 min
      mechanical_shock:
        levels:
          - applies_to: operating
            peak: 490 m/s^2
            wave_shape: half-sine
            duration: 6 ms
            count: 3
          - applies_to: survival-non-operating
            peak: 9810 m/s^2
            wave_shape: half-sine
            duration: 0.5 ms
            count: 3
      acceleration:
        linear:
          levels:
            - applies_to: operating
              acceleration: 196 m/s^2
              exposure: 5 min
        angular:
          levels:
            - applies_to: operating
              acceleration: 100 rad/s^2
              exposure: 1 min
      temperature:
        levels:
          - applies_to: operating
            range: -40 .. 85 degC
          - applies_to: storage
            range: -55 .. 105 degC
      thermal_shock:
        levels:
          - applies_to: survival-non-operating
            range: -55 .. 105 degC
            transition: 60 s
      thermal_radiation:
        applicable: false
        reason: The gyro is mounted inside an enclosed IMU and sees no radiant flux.
      pressure:
        levels:
          - applies_to: operating
            range: 10000 .. 110000 Pa
      acoustic_noise:
        levels:
          - applies_to: operating
            level: 140 dB
            band: 50 .. 10000 Hz
            exposure: 300 s
      humidity:
        levels:
          - applies_to: storage
            relative_humidity: 95 %
            temperature: 60 degC
            duration: 240 h
      air_currents:
        applicable: false
        reason: The gyro is sealed inside an IMU housing.
      fungus:
        applicable: false
        reason: The package and its materials are fungus-inert and the gyro is enclosed in an IMU.
      salt_spray:
        applicable: false
        reason: The gyro is enclosed in an IMU housing that carries the salt-spray requirement.
      nuclear_radiation:
        applicable: false
        reason: No radiation environment is specified for the tactical application.
      magnetic_fields:
        levels:
          - applies_to: operating
            field: 1 mT
            exposure: 60 s
      electromagnetic_fields:
        levels:
          - applies_to: operating
            standard: MIL-STD-461G RS103, 200 V/m, 2 MHz to 18 GHz
      sand_and_dust:
        applicable: false
        reason: The gyro is enclosed in an IMU housing.
      solar_radiation:
        applicable: false
        reason: The gyro is enclosed in an IMU housing.
      rain:
        applicable: false
        reason: The gyro is enclosed in an IMU housing.
  life:
    non_operating:
      storage: 15 years
      dormant: 10 years
    operating:
      duration: 50000 h
      start_cycles: 20000
  reliability:
    program:
      standard: MIL-HDBK-217F notice 2
    mtbf:
      minimum: 100000 h
quality:
  decision_rule: simple
  classification:
    remarks: Acceptance, qualification and reliability tests per 6.2, 6.3 and 6.4.
  acceptance:
    individual:
      remarks: >-
        Every gyro passes the acceptance tests of 6.6 marked acceptance below, in the order listed,
        after the 6.4.1 burn-in.
    sampling:
      plans:
        remarks: No sampling plan; every gyro is tested.
      sample_tests:
        remarks: None.
      rejection:
        remarks: A failed gyro may be reworked once and retested in full.
      defects:
        remarks: >-
          The manufacturer advises the procuring organization within 30 days of any defect found that
          may affect gyros already accepted.
  qualification:
    samples:
      count: 6
    tests:
      remarks: The qualification tests of 6.6 marked qualification below, on all six samples.
  reliability:
    burn_in:
      duration: 96 h
    # Zero-failure demonstration of the 100 000 h MTBF at 90 % confidence needs
    # ln(1/0.10) × 100 000 h = 230 259 h of combined operation: 30 units × 8000 h = 240 000 h.
    demonstration:
      units: 30
      hours_each: 8000 h
      total_hours: 240000 h
  conditions:
    remarks: Clause 11 applies to every test unless the test states otherwise.
delivery:
  preservation_and_packaging: Each gyro in a sealed antistatic moisture-barrier bag with desiccant and humidity indicator.
  packing: Bags in a foam-lined corrugated carton, 25 gyros per carton.
  marking: Part number, lot number, quantity and ESD caution label on each carton.
notes:
  intended_use:
    description: Rate sensor of a tactical IMU for guidance, stabilization and short-term navigation.
  ordering_data:
    specification: CVG-TAC-0490 revision A, 2026-12-13
    packaging_level: Commercial, level C
    shipment: Air freight
    sampling_tests: "no"
    preproduction_samples: 6
    data_package: Acceptance data sheet per gyro; qualification test report per lot.
  model_equation:
    form: digital
conditions:
  ambient:
    atmosphere:
      pressure:
        value: 101300 Pa ± 5000 Pa
      temperature:
        value: 23 degC ± 2 degC
      relative_humidity:
        range: 20 .. 70 %
    magnetic_field:
      limit: 0.1 mT
    radiation:
      remarks: Normal laboratory background only.
    seismic:
      tilt:
        limit: 20 urad
      linear_vibration:
        limit: 0.001 g
        band: 1 .. 1000 Hz
      angular_vibration:
        limit: 0.001 rad/s^2
        band: 1 .. 1000 Hz
  installation:
    thermal:
      rate_limit: 0.1 degC/min
    mechanical:
      alignment: 50 urad
  electrical:
    input_excitation:
      remarks: 3.3 V ± 0.05 V dc from a source below 0.1 ohm, ripple below 10 mV peak-to-peak.
    output_signals:
      remarks: SPI read by the test computer at 2000 Hz; DRDY loaded with 10 pF.
    connections:
      schematic: drawing EIS-ICD-4900, figure 6
  turn_on:
    sequence: Apply 3.3 V; wait 0.5 s; read the status register; start SPI burst reads on DRDY.
  turn_off:
    sequence: Stop SPI reads; remove 3.3 V.
  equipment:
    general:
      remarks: Test equipment accuracy at least four times better than the quantity measured.
    operating:
      list: 3.3 V laboratory supply, SPI interface board, test computer with data logger.
    test:
      list: Single-axis rate table (rate accuracy 10 ppm), thermal chamber, tilt fixture, vibration shaker.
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
        frequency: 60 Hz
        ramp_rate: 50 V/s
        duration: 60 s
  leak:
    classes: [qualification]
    setup:
      pressure: 4e5 Pa ± 2e4 Pa
      temperature: 25 degC ± 5 degC
  input_power:
    classes: [acceptance]
  turn_on_time:
    classes: [acceptance]
    setup:
      alignment: 1 mrad
      table_rate: 0 rad/s
    results:
      rate_tolerance: 0.01745 rad/s
  warm_up_time:
    classes: [acceptance]
    setup:
      starting_conditions: Gyro unpowered and soaked for 2 h at the ambient temperature of 11.1.1.1.2.
      starting_sequence: Turn-on procedure of 11.1.4.
      duration: 600 s
  polarity:
    classes: [acceptance]
    setup:
      table_rate: 0.175 rad/s
  operating_temperature_series:
    classes: [qualification]
    temperature_sensor:
      classes: [qualification]
      setup:
        stabilization: 2 h
        temperatures:
          - -40 degC ± 1 degC
          - 22.5 degC ± 1 degC
          - 85 degC ± 1 degC
        sensor_power: 0.001 W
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
        classes: [qualification]
      stability:
        classes: [qualification]
      hysteresis:
        classes: [qualification]
    sensitivities:
      classes: [qualification]
      temperature:
        classes: [qualification]
        setup:
          temperatures:
            - -40 degC ± 1 degC
            - -10 degC ± 1 degC
            - 22.5 degC ± 1 degC
            - 55 degC ± 1 degC
            - 85 degC ± 1 degC
          dwell: 1 h
      acceleration:
        classes: [qualification]
        setup:
          tilts:
            - 0 deg
            - 90 deg
            - 180 deg
          tilt_tolerance: 1 mrad
      other:
        classes: [qualification]
    setup:
      table_vertical: 0.1 mrad
      alignment: 1 mrad
      rates:
        - {input_rate: 490 deg/s, direction: positive, revolutions: 100, measurements: 10}
        - {input_rate: 300 deg/s, direction: positive, revolutions: 60, measurements: 10}
        - {input_rate: 100 deg/s, direction: positive, revolutions: 20, measurements: 10}
        - {input_rate: 30 deg/s, direction: positive, revolutions: 6, measurements: 10}
        - {input_rate: 10 deg/s, direction: positive, revolutions: 2, measurements: 10}
        - {input_rate: 10 deg/s, direction: negative, revolutions: 2, measurements: 10}
        - {input_rate: 30 deg/s, direction: negative, revolutions: 6, measurements: 10}
        - {input_rate: 100 deg/s, direction: negative, revolutions: 20, measurements: 10}
        - {input_rate: 300 deg/s, direction: negative, revolutions: 60, measurements: 10}
        - {input_rate: 490 deg/s, direction: negative, revolutions: 100, measurements: 10}
  input_rate_limits:
    classes: [acceptance]
  drift_rate_series:
    classes: [acceptance]
    bias:
      classes: [acceptance]
      repeatability:
        classes: [qualification]
        setup:
          repetitions: 10
      sensitivities:
        classes: [qualification]
        setup:
          temperature:
            first: 22.5 degC ± 1 degC
            additional:
              - -40 degC ± 1 degC
              - -10 degC ± 1 degC
              - 55 degC ± 1 degC
              - 85 degC ± 1 degC
          ramp:
            stabilization: 60 min
            start: -40 degC ± 1 degC
            end: 85 degC
            rate: 1 degC/min
    measurement_noise:
      classes: [qualification]
    random_drift:
      classes: [acceptance]
      angle_random_walk:
        classes: [acceptance]
      bias_instability:
        classes: [acceptance]
      rate_random_walk:
        classes: [qualification]
    setup:
      axis: ira
      orientation: vertical
      alignment: 1 mrad
      duration: 12 h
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
      alignment: 0.05 mrad
      table_rate: 1.745 rad/s ± 0.0017 rad/s
      revolutions: 20
      rate_match: 0.00002 rad/s
  angle_storage:
    classes: [qualification]
    normal_operation:
      classes: [qualification]
    over_range:
      classes: [qualification]
    power_interrupt:
      classes: [qualification]
  run_down_time:
    classes: [qualification]
  transfer_function:
    classes: [qualification]
    setup:
      alignment: 1 mrad
  generated_fields:
    classes: [qualification]
    electromagnetic_interference:
      classes: [qualification]
      purpose: Shows the emissions and susceptibility of 5.5.10.
      equipment: EMI test chamber and receivers per MIL-STD-461G.
      setup:
        procedure: MIL-STD-461G CE102, CS101, CS114, RE102 and RS103, gyro powered and its output logged.
    acoustic_noise:
      classes: [qualification]
      purpose: Shows the acoustic emission of 5.4.7.
      equipment: Anechoic chamber, calibrated microphone and sound level meter.
      setup:
        procedure: Microphone at 10 cm from the package, gyro operating at rest; A-weighted level recorded.
  environment:
    classes: [qualification]
    temperature:
      classes: [qualification]
      purpose: Shows operation over the 5.6.4.4 temperature range and survival of the storage range.
      equipment: Thermal chamber with rate-table slip rings.
      setup:
        procedure: MIL-STD-810H methods 501.7 and 502.7; bias and scale factor checked at each extreme.
    mechanical_shock:
      classes: [qualification]
      purpose: Shows the 5.6.4.2 shock levels.
      equipment: Drop shock machine with accelerometer.
      setup:
        procedure: MIL-STD-810H method 516.8, three shocks in each direction of each axis.
    thermal_shock:
      classes: [qualification]
      purpose: Shows survival of the 5.6.4.5 thermal shock.
      equipment: Two-zone thermal shock chamber.
      setup:
        procedure: MIL-STD-883L method 1011, condition B, 15 cycles, non-operating.
    vibration:
      classes: [qualification]
      purpose: Shows the 5.6.4.1 vibration levels.
      equipment: Electrodynamic shaker and angular vibration table.
      setup:
        procedure: Sinusoidal sweeps of 5.6.4.1, then the coning and eigenfrequency sensitivities of 5.3.3.1.2.
      linear:
        classes: [qualification]
        purpose: Shows the 5.6.4.1.1 linear vibration levels.
        equipment: Electrodynamic shaker.
        setup:
          procedure: MIL-STD-810H method 514.8, each axis, gyro operating and output logged.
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
          procedure: MIL-STD-810H method 513.8, procedure II.
      angular:
        classes: [qualification]
        purpose: Shows the 5.6.4.3.2 angular acceleration.
        equipment: Rate table with programmable acceleration.
        setup:
          procedure: Ramp about the input axis at the level of 5.6.4.3.2.
    humidity:
      classes: [qualification]
      purpose: Shows survival of the 5.6.4.9 humidity.
      equipment: Humidity chamber.
      setup:
        procedure: MIL-STD-810H method 507.6, non-operating, then the acceptance tests.
    acoustic_noise:
      classes: [qualification]
      purpose: Shows operation in the 5.6.4.8 acoustic field.
      equipment: Reverberant acoustic chamber.
      setup:
        procedure: MIL-STD-810H method 515.8, gyro operating, output logged.
    pressure:
      classes: [qualification]
      purpose: Shows operation over the 5.6.4.7 pressure range.
      equipment: Altitude chamber.
      setup:
        procedure: MIL-STD-810H method 500.6, procedure II.
    magnetic_fields:
      classes: [qualification]
      purpose: Shows the 5.6.4.14 magnetic field tolerance.
      equipment: Helmholtz coil.
      setup:
        procedure: 1 mT along each axis for 60 s, bias recorded.
    electromagnetic_fields:
      classes: [qualification]
      purpose: Shows the 5.6.4.15 field tolerance and the 5.5.11 ESD immunity.
      equipment: EMC chamber and ESD simulator.
      setup:
        procedure: MIL-STD-461G RS103; ESD per ANSI/ESDA/JEDEC JS-001 at 2000 V human body model.
  life:
    classes: [qualification]
    non_operating:
      classes: [qualification]
      setup:
        storage_period: 6 months
        dormant_period: 6 months
    operating:
      classes: [qualification]
      setup:
        check_interval: 7 days
        duration: 12 months
  reliability:
    classes: [reliability]
project:
  quality_factor: 20000
  bandwidth: 200 Hz
  bandwidth_definition: minus-3-db-gain
  word_length: 24
  data_rate: 2000 Hz
  latitude: 51.5 deg
  table_rate_accuracy: 10 ppm
  fixture_alignment: 10 arcsec
  reliability_confidence: 90 %
  # Transfer function test points (12.15.3) from well below to 2.5 times the 200 Hz bandwidth.
  transfer_function_frequencies: 1 .. 500 Hz
