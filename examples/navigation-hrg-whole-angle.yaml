# yaml-language-server: $schema=../schemas/cvgspec.schema.json
#
# Navigation-grade hemispherical resonator gyro (HRG), whole-angle (rate-integrating) operation,
# digital angle-increment output. A fused-silica hemispherical shell with metallized electrodes,
# n = 2 standing wave free to precess, in a vacuum housing with getter, with control electronics that
# sustain the wave amplitude, null the quadrature and read the wave angle. The figures are of the order
# of published navigation-grade HRG figures (bias stability of thousandths of a °/h, ARW below
# 0.001 °/√h, Q of ten million); they are this example's own, not copied from any one product.
#
# Design arithmetic the values below follow (so that `check` finds them mutually consistent):
# - output: the wave angle is read every 1 ms (1000 Hz) and delivered as a 32-bit accumulated angle of
#   1e-4 °/LSB (0.36″); at the ±200 °/s limit one sample advances 0.2 ° = 2000 LSB, and the 32-bit
#   counter wraps after 2^31 × 1e-4 ° ≈ 214 748 ° (≈ 18 min at full rate), read modulo 2^32;
# - quantization Q = LSB/√12 = 0.36″/√12 ≈ 0.10″, inside the 0.2″ limit;
# - scale factor tolerance ±20 ppm (a geometric, wave-pattern factor of about 0.277 for n = 2, trimmed
#   and compensated) covers temperature 5 ppm + linearity 2 ppm + asymmetry 1 ppm + repeatability
#   2 ppm + stability 1 ppm; the 0.5 ppm rate-table accuracy keeps the test four times better;
# - bias ±0.015 °/h includes the ambient temperature sensitivity 2e-4 (°/h)/°C over ±55.5 °C about
#   15.5 °C (±0.011 °/h) under the internal temperature control, and 0.01 °/h (1σ) repeatability;
#   `check --simulate` set these: in a 100 h run the flicker floor alone scatters each run's mean
#   bias by thousandths of a °/h, so tighter bias, repeatability (10 runs) or temperature slopes
#   (five temperatures) could not be told from twice their value, and a K or R large enough for
#   the run to resolve would move the bias by more than its limit (neither is stated);
# - the Allan-variance floor (bias instability 0.003 °/h) sits near τ ≈ 1–10 h, where the ARW term is
#   N/√τ = 0.0007 °/h at 1 h; a 100 h static record at 1 s gives ≥ 10 independent clusters at 10 h;
# - Q = 1.0e7 at 4998 Hz gives a ring-down time constant Q/(π f) ≈ 637 s, above the 300 s run-down
#   requirement; the wave keeps its angle through the 50 ms power interruption of 5.3.7.3.
document:
  application: inertial measurement unit
  model_number: HN-5A, part number 500-0005-01, change letter B
  specification_number: CVG-NAV-0005
  manufacturer: Example Inertial Sensors Ltd.
  title: Navigation-grade hemispherical resonator gyro, whole-angle mode, digital angle output
  revision: B
  date: 2026-12-13
gyro:
  resonator_structure: >-
    Fused-silica hemispherical shell resonator, 30 mm diameter, n = 2 wine-glass standing wave, with
    metallized forcer and pickoff electrodes, sealed under vacuum with a getter, operated in whole-angle
    mode (the standing wave precesses freely; its angle is read and the output is the angle increment).
  mode: whole-angle
  output: digital
documents:
  specifications:
    government:
      list:
        - number: MIL-PRF-38534
          title: Hybrid microcircuits, general specification for
          date: 2019-07-29
          revision: L
    industry:
      list:
        - number: RTCA DO-160
          title: Environmental conditions and test procedures for airborne equipment
          date: 2010-12-08
          revision: G
    company:
      list:
        - number: EIS-PS-0510
          title: Process specification, fused-silica resonator finishing and vacuum sealing
          date: 2025-08-01
          revision: D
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
        - number: MIL-STD-1540
          title: Product verification requirements for launch, upper stage, and space vehicles
          date: 2002-04-26
          revision: E
    industry:
      list:
        - number: IEEE Std 528
          title: IEEE Standard for Inertial Sensor Terminology
          date: 2019-09-05
          revision: "2019"
        - number: IEEE Std 952
          title: IEEE Standard Specification Format Guide and Test Procedure for Single-Axis Interferometric Fiber Optic Gyros
          date: 2020-02-01
          revision: "2020"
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
        - number: EIS-ICD-0005
          title: Interface control drawing, HN-5A
          date: 2026-10-05
          revision: B
        - number: EIS-OD-0005
          title: Outline drawing, HN-5A
          date: 2026-10-05
          revision: B
  other:
    list:
      - number: EIS-AN-205
        title: Application note, RS-422 angle output protocol of the HN-5A
        date: 2026-10-05
        revision: A
requirements:
  general:
    precedence:
      remarks: The purchase order governs, then this specification, then the documents of clause 4.
    deliverables:
      remarks: >-
        Each gyro is delivered with its calibration file (scale factor, bias, bias temperature model,
        misalignment) and its acceptance test data sheet, including the 100 h Allan-variance plot.
    other:
      remarks: The calibration file is also stored in the gyro's non-volatile memory and read over the output link.
  performance:
    exceptions_clause: 5.6.3.1
  input_rate_limits:
    ranges:
      - positive: 200 deg/s
        negative: -200 deg/s
  scale_factor:
    ranges:
      - nominal: 0.0001 deg/LSB ± 20 ppm
    errors:
      linearity:
        of_full_scale: 2 ppm
        statistic: maximum
      asymmetry:
        limit: 1 ppm
      repeatability:
        limit: 2 ppm
        statistic: 1-sigma
        conditions: power-off of at least 12 h, one temperature cycle over the operating range and a remount on the rate table between periods
      stability:
        limit: 1 ppm
        statistic: 1-sigma
        period: 30 days
      hysteresis:
        temperature:
          limit: 1 ppm
          range: -40 .. 71 degC
        rate:
          limit: 1 ppm
          input_range: 200 deg/s
      other:
        remarks: >-
          The periodic scale factor error of whole-angle operation (a function of twice the wave angle,
          from residual damping and frequency asymmetry) shall not exceed 2 ppm peak after compensation.
    sensitivities:
      temperature:
        limit: 5 ppm
        reference_temperature: 15.5 degC
        range: -40 .. 71 degC
      acceleration:
        limit: 1 ppm
        acceleration: 98.1 m/s^2
      other:
        remarks: Supply voltage sensitivity below 0.5 ppm/V over 26 V to 30 V.
  drift_rate:
    systematic:
      compensation: internal
    bias:
      limit: 0.015 deg/h
      sign: plus-minus
      trend:
        limit: 0.0002 (deg/h)/h
        period: 100 h
      repeatability:
        limit: 0.01 deg/h
        statistic: 1-sigma
        conditions: power-off of at least 12 h and a remount on the test fixture between runs; ten runs over at least five days
    environmental:
      acceleration:
        limit: 0.002 deg/h
        acceleration: 98.1 m/s^2
      temperature:
        limit: 0.0002 (deg/h)/degC
      temperature_gradient:
        limit: 0.005 (deg/h)/(degC/m)
      temperature_ramp:
        applicable: false
        reason: >-
          Not stated: 12.11.4.3.2 divides the largest bias change over the 12.11.3.3.2 ramp by the
          ramp rate, which charges the static sensitivity of 5.3.3.1.2.b to it, DT·ΔT/Ṫ =
          0.0002 (deg/h)/degC × 111 °C / (0.5 °C/min) = 2.66 (deg/h)/(degC/s), 5.3 times a limit of 0.5 (cvgspec check --simulate); the bias budget of 5.3.3.1.1 bounds the ramp
          effects instead.
      temperature_hysteresis:
        range: -40 .. 71 degC
        limit: 0.002 deg/h
      coning:
        limit: 0.05 (deg/h)/(g^2/Hz)
      difference_frequency:
        applicable: false
        reason: Stated for open-loop gyros; in whole-angle mode the wave precesses freely and nothing saturates at the mode split.
      drive_frequency:
        applicable: false
        reason: Stated for open-loop gyros only; this gyro operates in whole-angle mode.
      pickoff_frequency:
        applicable: false
        reason: Stated for open-loop gyros only; this gyro operates in whole-angle mode.
      eigenfrequencies:
        limit: 0.05 (deg/h)/(g^2/Hz)
      cross_axis:
        limit: 0.02 (deg/h)/(g^2/Hz)
      pickoff_asymmetry:
        # Only the whole-angle half applies to a whole-angle gyro; the open-loop half stays empty.
        whole_angle:
          limit: 0.001 (deg/sqrt(Hz))/(g/sqrt(Hz))
          frequency_range: 20 .. 2000 Hz
      other:
        remarks: Supply ripple of 100 mV peak-to-peak, 10 Hz to 100 kHz, shall not change the bias by more than 0.001 deg/h.
    random:
      angle_random_walk:
        limit: 0.0007 deg/sqrt(h)
      bias_instability:
        limit: 0.003 deg/h
      rate_random_walk:
        applicable: false
        reason: >-
          Not stated: the 100 h drift run resolves K only from about 0.002 (deg/h)/sqrt(h) up (check
          finds r = 3 at 0.0005), and a gyro at such a K would wander by K·sqrt(T/3) = 0.012 deg/h over
          the run, more than the bias limit allows (check --simulate); the bias trend, repeatability and
          instability limits bound the slow drift instead.
      ramp:
        applicable: false
        reason: >-
          Not stated: a ramp of 0.0002 (deg/h)/h would move the bias by R·T/2 = 0.01 deg/h over the
          100 h drift run, most of the bias limit; the bias trend of 5.3.3.1.1 bounds slow drift.
      quantization:
        limit: 0.2 arcsec
      markov:
        applicable: false
        reason: No correlated noise term is specified; the Allan-variance fit uses N, B, K, R and Q only.
  input_axis_alignment:
    misalignment:
      limit: 100 urad
    repeatability:
      # 10 urad, not 5: each 12.12.3.2 repetition remounts the gyro within the 5 urad perpendicularity
      # of 12.12.3.1, which alone scatters the angles by 2.9 urad (1σ) (check --simulate found r > 2)
      limit: 10 urad
      statistic: 1-sigma
      conditions: removal from and remounting on the fixture, with a power cycle, between runs
    sensitivities:
      remarks: Misalignment change over -40 degC to 71 degC below 5 urad; under 98.1 m/s^2 below 2 urad.
  operating_temperature:
    value: 75 degC ± 0.5 degC
  activation_time:
    turn_on:
      accuracy: 0.01 deg/s
      input_rate: 0 deg/s
      time: 5 s
    warm_up:
      time: 1800 s
  angle_storage:
    normal_operation:
      applicable: false
      reason: >-
        Stated for force-rebalance operation; in whole-angle mode the stored angle is the measured
        angle itself and is unbounded by design.
    over_range:
      applicable: false
      reason: >-
        Stated for force-rebalance operation; in whole-angle mode there is no rebalance loop to
        saturate, the wave precesses at any rate.
    power_interrupt:
      interruption: 50 ms
      limit: 0.002 deg
  run_down_time:
    minimum: 300 s
  polarities:
    input_axis:
      drawing: drawing EIS-OD-0005, figure 1
    output_signals:
      drawing: drawing EIS-ICD-0005, figure 4
  mechanical_isolation:
    remarks: >-
      No isolator inside the gyro; the IMU block provides isolation with a 250 Hz suspension. The
      vibration the gyro emits is below 0.001 g at its mounting flange (verified with the
      generated-fields tests of 6.6.16).
  transfer_function:
    figure: drawing EIS-ICD-0005, figure 6
  reference_constants:
    drive_frequency:
      nominal: 4998 Hz
    sense_frequency:
      nominal: 4998.001 Hz
    other_resonances:
      list:
        - frequency: 2400 Hz
        - frequency: 8100 Hz
    pickoff_orientation:
      angle: 45 deg
  mechanical:
    exterior_surface:
      remarks: Titanium housing, passivated, free of burrs, scratches and foreign material.
    outline:
      drawing: drawing EIS-OD-0005, figure 1
    axes:
      index: pin
      drawing: drawing EIS-OD-0005, figure 2
    weight:
      value: 450 g ± 15 g
    seal:
      leak_rate: 1e-10 cm^3/s
      pressure: 4e5 Pa ± 2e4 Pa
      temperature: 25 degC ± 5 degC
      duration: 120 min
    identification:
      drawing: drawing EIS-OD-0005, figure 3
      axes_marking: drawing EIS-OD-0005, figure 2
    acoustic_noise:
      standard: MIL-STD-810H method 515.8
  electrical:
    schematic:
      remarks: Connector pinout, RS-422 lines, sync input and test points per drawing EIS-ICD-0005.
    impedances:
      value: 120 ohm
    input_power:
      limit: 6 W
    test_points:
      remarks: Wave amplitude, quadrature and frequency-tracking error are available on the maintenance port.
    grounding:
      remarks: Signal ground isolated from the case by more than 1 Mohm; shield on the connector shell.
    output_signals:
      remarks: >-
        Angle words on an RS-422 link at 1000 Hz, framed by a synchronisation pulse. The angle output is
        a digital word, not a pulse-type signal, so the Figure 2 wave shape has no value to state.
    temperature_sensors:
      # Platinum resistance thermometer on the resonator base, read through a 1 mA current source.
      output: 0.129 V ± 0.001 V
      self_heating: 0.05 degC
      scale_factor_sign: positive
      scale_factor: 0.000385 V/degC ± 0.000001 V/degC
    insulation_resistance:
      minimum: 100 Mohm
      voltage: 500 V ± 25 V
      duration: 60 s ± 5 s
    dielectric_strength:
      leakage_current: 1000 nA
      voltage: 500 V ± 25 V
      frequency: 60 Hz
      duration: 60 s ± 5 s
    electromagnetic_interference:
      standard: MIL-STD-461G (CE102, CS101, CS114, CS116, RE102, RS103)
    esd:
      standard: ANSI/ESDA/JEDEC JS-001
      level: 4000 V
      model: human-body-model
  environmental:
    storage:
      remarks: Levels marked storage in 5.6.4.
    transport:
      remarks: Levels marked transport in 5.6.4, packaged per clause 7.
    operation:
      operating:
        degraded_environments: vibration of 5.6.4.1.1 operating level (bias limit doubled during exposure)
      survival_operating:
        remarks: Levels marked survival-operating in 5.6.4.
      survival_non_operating:
        remarks: Levels marked survival-non-operating in 5.6.4.
    environments:
      vibration:
        linear:
          levels:
            - applies_to: operating
              displacement: 0.1 cm
              displacement_band: 10 .. 40 Hz
              acceleration: 39 m/s^2
              acceleration_band: 40 .. 2000 Hz
              sweep_rate: 1 min
              exposure: 60 min
            - applies_to: transport
              displacement: 0.25 cm
              displacement_band: 5 .. 30 Hz
              acceleration: 49 m/s^2
              acceleration_band: 30 .. 500 Hz
              sweep_rate: 1 min
              exposure: 90 min
        angular:
          levels:
            - applies_to: operating
              acceleration: 100 rad/s^2
              band: 5 .. 200 Hz
              sweep_rate: 2 min
              exposure: 20 min
      mechanical_shock:
        levels:
          - applies_to: operating
            peak: 147 m/s^2
            wave_shape: half-sine
            duration: 11 ms
            count: 3
          - applies_to: survival-non-operating
            peak: 981 m/s^2
            wave_shape: half-sine
            duration: 6 ms
            count: 3
      acceleration:
        linear:
          levels:
            - applies_to: operating
              acceleration: 98.1 m/s^2
              exposure: 5 min
        angular:
          levels:
            - applies_to: operating
              acceleration: 20 rad/s^2
              exposure: 1 min
      temperature:
        levels:
          - applies_to: operating
            range: -40 .. 71 degC
          - applies_to: storage
            range: -55 .. 85 degC
      thermal_shock:
        levels:
          - applies_to: survival-non-operating
            range: -55 .. 85 degC
            transition: 300 s
      thermal_radiation:
        applicable: false
        reason: The gyro is mounted inside an enclosed IMU and sees no radiant flux.
      pressure:
        levels:
          - applies_to: operating
            range: 11600 .. 106000 Pa
      acoustic_noise:
        levels:
          - applies_to: operating
            level: 130 dB
            band: 50 .. 10000 Hz
            exposure: 600 s
      humidity:
        levels:
          - applies_to: storage
            relative_humidity: 95 %
            temperature: 55 degC
            duration: 240 h
      air_currents:
        applicable: false
        reason: The gyro is sealed inside an IMU housing.
      fungus:
        levels:
          - applies_to: storage
      salt_spray:
        levels:
          - applies_to: transport
            concentration: 5 %
            exposure: 48 h
      nuclear_radiation:
        levels:
          - applies_to: operating
            dose: 10 J/kg
            dose_rate: 0.001 (J/kg)/s
            particles: protons
            fluence: 1e10 1/cm^2
            energy: 30 MeV
      magnetic_fields:
        levels:
          - applies_to: operating
            field: 0.5 mT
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
      storage: 20 years
      dormant: 15 years
    operating:
      duration: 150000 h
      start_cycles: 10000
  reliability:
    program:
      standard: MIL-HDBK-217F notice 2
    mtbf:
      minimum: 500000 h
quality:
  classification:
    remarks: Acceptance, qualification and reliability tests per 6.2, 6.3 and 6.4.
  acceptance:
    individual:
      remarks: >-
        Every gyro passes the acceptance tests of 6.6 marked acceptance below, in the order listed,
        after the 6.4.1 burn-in, and again after the acceptance vibration.
    sampling:
      plans:
        remarks: No sampling plan; every gyro is tested.
      sample_tests:
        remarks: None.
      rejection:
        remarks: A failed gyro is analysed for root cause before any rework; reworked gyros repeat all acceptance tests.
      defects:
        remarks: >-
          The manufacturer advises the procuring organization within 10 working days of any defect found
          that may affect gyros already accepted.
  qualification:
    samples:
      count: 3
    tests:
      remarks: The qualification tests of 6.6 marked qualification below, on three gyros of the first production lot.
  reliability:
    burn_in:
      duration: 500 h
    # Zero-failure demonstration of the 500 000 h MTBF at 60 % confidence needs
    # ln(1/0.40) × 500 000 h = 458 145 h of combined operation: 24 units × 20 000 h = 480 000 h.
    demonstration:
      units: 24
      hours_each: 20000 h
      total_hours: 480000 h
  conditions:
    remarks: Clause 11 applies to every test unless the test states otherwise.
delivery:
  preservation_and_packaging: Each gyro with its connector caps in a sealed antistatic bag, nitrogen purged, with desiccant.
  packing: One gyro per shock-mounted reusable container with a 50 g shock indicator.
  marking: Part number, serial number, ESD and FRAGILE labels; shock indicator visible.
notes:
  intended_use:
    description: Gyro of a navigation-grade strapdown IMU for aircraft, ships and long-duration autonomous navigation, including gyrocompassing.
  ordering_data:
    specification: CVG-NAV-0005 revision B, 2026-12-13
    packaging_level: Level A, reusable container
    shipment: Air freight, attended
    sampling_tests: "no"
    preproduction_samples: 3
    data_package: Calibration file and acceptance data sheet per gyro; qualification and reliability test reports.
  model_equation:
    form: whole-angle
conditions:
  ambient:
    atmosphere:
      pressure:
        value: 101300 Pa ± 5000 Pa
      temperature:
        value: 23 degC ± 1 degC
      relative_humidity:
        range: 30 .. 60 %
    magnetic_field:
      limit: 0.06 mT
    radiation:
      remarks: Normal laboratory background only.
    seismic:
      tilt:
        limit: 5 urad
      linear_vibration:
        limit: 0.0001 g
        band: 0.1 .. 100 Hz
      angular_vibration:
        limit: 0.0001 rad/s^2
        band: 0.1 .. 100 Hz
  installation:
    thermal:
      rate_limit: 0.02 degC/min
    mechanical:
      alignment: 10 urad
  electrical:
    input_excitation:
      remarks: 28 V ± 0.5 V dc from a source below 0.1 ohm, ripple below 50 mV peak-to-peak.
    output_signals:
      remarks: RS-422 angle words and sync pulse terminated in 120 ohm at the test computer.
    connections:
      schematic: drawing EIS-ICD-0005, figure 7
  turn_on:
    sequence: Apply 28 V; wait for the temperature-control ready flag and the wave-amplitude lock flag; start recording.
  turn_off:
    sequence: Stop recording; remove 28 V.
  equipment:
    general:
      remarks: Test equipment accuracy at least four times better than the quantity measured; seismic pier isolated from the building.
    operating:
      list: 28 V laboratory supply, RS-422 interface, test computer with data logger, rubidium time base.
    test:
      list: Two-axis rate and position table on a seismic pier (rate accuracy 0.5 ppm averaged over 360 deg, position 1 arcsec), thermal chamber, centrifuge, vibration shaker.
    software:
      list: EIS TestLab 4.2 for acquisition, Allan-variance and PSD reduction.
tests:
  examination_mechanical:
    classes: [acceptance]
  examination_electrical:
    classes: [acceptance]
    insulation_resistance:
      classes: [acceptance]
      setup:
        voltage: 500 V ± 25 V
        duration: 60 s ± 5 s
    impedances:
      classes: [acceptance]
      setup:
        duration: 10 s ± 1 s
    dielectric_strength:
      classes: [qualification]
      setup:
        voltage: 500 V ± 25 V
        frequency: 60 Hz
        ramp_rate: 100 V/s
        duration: 60 s
  leak:
    classes: [acceptance]
    setup:
      pressure: 4e5 Pa ± 2e4 Pa
      temperature: 25 degC ± 5 degC
  input_power:
    classes: [acceptance]
  turn_on_time:
    classes: [acceptance]
    setup:
      alignment: 0.1 mrad
      table_rate: 0 rad/s
    results:
      rate_tolerance: 0.0001745 rad/s
  warm_up_time:
    classes: [acceptance]
    setup:
      starting_conditions: Gyro unpowered and soaked for 8 h at the ambient temperature of 11.1.1.1.2.
      starting_sequence: Turn-on procedure of 11.1.4.
      duration: 7200 s
  polarity:
    classes: [acceptance]
    setup:
      table_rate: 0.175 rad/s
  operating_temperature_series:
    classes: [acceptance]
    temperature_sensor:
      classes: [qualification]
      setup:
        stabilization: 8 h
        temperatures:
          - -40 degC ± 0.5 degC
          - 15.5 degC ± 0.5 degC
          - 71 degC ± 0.5 degC
        sensor_power: 0.0002 W
    operating_temperature:
      classes: [acceptance]
      setup:
        stabilization: 2 h
        chamber_rate: 1 degC/min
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
            - -40 degC ± 0.5 degC
            - -10 degC ± 0.5 degC
            - 15.5 degC ± 0.5 degC
            - 40 degC ± 0.5 degC
            - 71 degC ± 0.5 degC
          dwell: 4 h
      acceleration:
        classes: [qualification]
        setup:
          tilts:
            - 0 deg
            - 90 deg
            - 180 deg
          tilt_tolerance: 0.1 mrad
      other:
        classes: [qualification]
    setup:
      table_vertical: 0.02 mrad
      alignment: 0.05 mrad
      rates:
        - {input_rate: 200 deg/s, direction: positive, revolutions: 200, measurements: 10}
        - {input_rate: 100 deg/s, direction: positive, revolutions: 100, measurements: 10}
        - {input_rate: 30 deg/s, direction: positive, revolutions: 30, measurements: 10}
        - {input_rate: 10 deg/s, direction: positive, revolutions: 10, measurements: 10}
        - {input_rate: 1 deg/s, direction: positive, revolutions: 1, measurements: 10}
        - {input_rate: 1 deg/s, direction: negative, revolutions: 1, measurements: 10}
        - {input_rate: 10 deg/s, direction: negative, revolutions: 10, measurements: 10}
        - {input_rate: 30 deg/s, direction: negative, revolutions: 30, measurements: 10}
        - {input_rate: 100 deg/s, direction: negative, revolutions: 100, measurements: 10}
        - {input_rate: 200 deg/s, direction: negative, revolutions: 200, measurements: 10}
  input_rate_limits:
    classes: [acceptance]
  drift_rate_series:
    classes: [acceptance]
    bias:
      classes: [acceptance]
      repeatability:
        classes: [acceptance]
        setup:
          repetitions: 10
      sensitivities:
        classes: [qualification]
        setup:
          temperature:
            first: 15.5 degC ± 0.5 degC
            additional:
              - -40 degC ± 0.5 degC
              - -10 degC ± 0.5 degC
              - 40 degC ± 0.5 degC
              - 71 degC ± 0.5 degC
          # 5.3.3.1.2 d) is not stated, so a release does not need this ramp; it is the run whose
          # reduction the reason of 5.3.3.1.2 d) computes, and `simulate --scene temperature` runs it.
          ramp:
            stabilization: 240 min
            start: -40 degC ± 0.5 degC
            end: 71 degC
            rate: 0.5 degC/min
    measurement_noise:
      classes: [acceptance]
    random_drift:
      classes: [acceptance]
      angle_random_walk:
        classes: [acceptance]
      bias_instability:
        classes: [acceptance]
    setup:
      axis: ira
      orientation: vertical
      alignment: 0.05 mrad
      duration: 100 h
      sample_interval: 1 s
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
      alignment: 0.005 mrad
      table_rate: 0.1745 rad/s ± 0.00002 rad/s
      revolutions: 20
      rate_match: 0.000001 rad/s
  angle_storage:
    classes: [qualification]
    power_interrupt:
      classes: [qualification]
  run_down_time:
    classes: [acceptance]
  transfer_function:
    classes: [qualification]
    setup:
      alignment: 0.1 mrad
  generated_fields:
    classes: [qualification]
    electromagnetic_interference:
      classes: [qualification]
      purpose: Shows the emissions and susceptibility of 5.5.10.
      equipment: EMI test chamber and receivers per MIL-STD-461G.
      setup:
        procedure: MIL-STD-461G CE102, CS101, CS114, CS116, RE102 and RS103, gyro powered and its output logged.
    acoustic_noise:
      classes: [qualification]
      purpose: Shows the acoustic emission of 5.4.7.
      equipment: Anechoic chamber, calibrated microphone and sound level meter.
      setup:
        procedure: Microphone at 30 cm from the housing, gyro operating at rest; level recorded 20 Hz to 20 kHz.
  environment:
    classes: [qualification]
    temperature:
      classes: [qualification]
      purpose: Shows operation over the 5.6.4.4 temperature range and survival of the storage range.
      equipment: Thermal chamber on the rate table.
      setup:
        procedure: MIL-STD-810H methods 501.7 and 502.7; bias and scale factor checked at each extreme.
    mechanical_shock:
      classes: [qualification]
      purpose: Shows the 5.6.4.2 shock levels.
      equipment: Drop shock machine with accelerometer.
      setup:
        procedure: MIL-STD-810H method 516.8, procedure I, three shocks in each direction of each axis.
    thermal_shock:
      classes: [qualification]
      purpose: Shows survival of the 5.6.4.5 thermal shock.
      equipment: Two-zone thermal shock chamber.
      setup:
        procedure: MIL-STD-810H method 503.7, -55 degC to 85 degC, 5 cycles, non-operating.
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
    fungus:
      classes: [qualification]
      purpose: Shows the 5.6.4.11 fungus resistance of the housing materials.
      equipment: Fungus chamber.
      setup:
        procedure: MIL-STD-810H method 508.8, 28 days, non-operating.
    humidity:
      classes: [qualification]
      purpose: Shows survival of the 5.6.4.9 humidity.
      equipment: Humidity chamber.
      setup:
        procedure: MIL-STD-810H method 507.6, non-operating, then the acceptance tests.
    salt_spray:
      classes: [qualification]
      purpose: Shows the 5.6.4.12 salt spray resistance.
      equipment: Salt fog chamber.
      setup:
        procedure: MIL-STD-810H method 509.7, 5 % NaCl, 24 h wet and 24 h dry.
    acoustic_noise:
      classes: [qualification]
      purpose: Shows operation in the 5.6.4.8 acoustic field.
      equipment: Reverberant acoustic chamber.
      setup:
        procedure: MIL-STD-810H method 515.8, gyro operating, output logged.
    nuclear_radiation:
      classes: [qualification]
      purpose: Shows the 5.6.4.13 total dose and proton tolerance of the electronics.
      equipment: Cobalt-60 source and proton beam facility.
      setup:
        procedure: MIL-STD-883L method 1019 total dose at 0.001 (J/kg)/s; proton fluence of 5.6.4.13 at 30 MeV.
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
        procedure: 0.5 mT along each axis for 60 s, bias recorded.
    electromagnetic_fields:
      classes: [qualification]
      purpose: Shows the 5.6.4.15 field tolerance and the 5.5.11 ESD immunity.
      equipment: EMC chamber and ESD simulator.
      setup:
        procedure: MIL-STD-461G RS103; ESD per ANSI/ESDA/JEDEC JS-001 at 4000 V human body model.
  life:
    classes: [qualification]
    non_operating:
      classes: [qualification]
      setup:
        storage_period: 12 months
        dormant_period: 12 months
    operating:
      classes: [qualification]
      setup:
        check_interval: 30 days
        duration: 24 months
  reliability:
    classes: [reliability]
additional:
  tests:
    - id: T-1
      title: Angle white noise under broadband vibration
      procedure: >-
        Mount the operating gyro on the shaker; apply flat random vibration of 0.01 g^2/Hz, 20 Hz to
        2000 Hz, along each axis in turn for 30 min; record the angle output at 1000 Hz and compute the
        angle white noise from the Allan variance at short cluster times (12.11.4.1.2) with and without
        vibration. The increase divided by the vibration amplitude spectral density (0.1 g/sqrt(Hz))
        shall meet 5.3.3.1.2.l.
      verifies: ["5.3.3.1.2.l"]
      classes: [qualification]
project:
  quality_factor: 10000000
  bandwidth: 300 Hz
  bandwidth_definition: minus-3-db-gain
  word_length: 32
  data_rate: 1000 Hz
  latitude: 45.2 deg
  table_rate_accuracy: 0.5 ppm
  fixture_alignment: 1 arcsec
  reliability_confidence: 60 %
