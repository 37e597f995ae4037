# IEEE Std 1431-2004, Part II (test procedure), clauses 9 to 12. Same fields as part1.yaml.
# Clause-12 clauses have no node of their own: their blank keys are placed below the node of the 6.6
# test method that the nearest enclosing procedure carries out (or of the methods named in `under`;
# "6.6.17.*" = every subclause of 6.6.17). Setup blanks use keys "setup.…", results blanks "results.…".
clauses:
  - id: "9"
    title: Test procedure overview
    role: overview
    summary: Identifies the gyro the test procedure applies to.
    blanks:
      - {path: document.model_number, name: "model number, part number, change letter and other identification", kind: text}
      - {path: document.specification_number, name: "gyro specification number", kind: text}
      - {path: document.manufacturer, name: "manufacturer", kind: text}
  - {id: "10", title: "Description", role: overview, summary: "The gyro under test is a single-axis CVG described by the model equation of 8.3."}

  - {id: "11", title: "Test conditions and test equipment", role: heading, path: conditions, summary: "Standard test conditions and equipment that apply unless a test says otherwise."}
  - {id: "11.1", title: "Standard test conditions", role: heading}
  - {id: "11.1.1", title: "Ambient environment", role: heading, key: ambient}
  - {id: "11.1.1.1", title: "Atmospheric conditions", role: heading, key: atmosphere}
  - {id: "11.1.1.1.1", title: "Pressure", role: condition, key: pressure, summary: "Ambient pressure of the test area.", blanks: [{key: value, name: "pressure", kind: tolerance, units: [Pa], open_unit: true, tolerance_units: [Pa], open_tolerance_unit: true}]}
  - {id: "11.1.1.1.2", title: "Ambient temperature", role: condition, key: temperature, summary: "Ambient temperature of the test area.", blanks: [{key: value, name: "ambient temperature", kind: tolerance, units: [degC], tolerance_units: [degC]}]}
  - {id: "11.1.1.1.3", title: "Relative humidity", role: condition, key: relative_humidity, summary: "Range of relative humidity.", blanks: [{key: range, name: "relative humidity", kind: range, units: ["%"]}]}
  - {id: "11.1.1.2", title: "Magnetic field", role: condition, key: magnetic_field, summary: "Largest ambient magnetic field (and its direction where it matters).", blanks: [{key: limit, name: "magnetic field", kind: value, units: [mT, G]}]}
  - {id: "11.1.1.3", title: "Radiation", role: condition, key: radiation, summary: "Types and intensity limits of ambient radiation."}
  - {id: "11.1.1.4", title: "Seismic conditions", role: heading, key: seismic}
  - {id: "11.1.1.4.1", title: "Tilt", role: condition, key: tilt, summary: "Stability of the mounting with respect to the local vertical.", blanks: [{key: limit, name: "tilt stability", kind: value, units: [urad], open_unit: true}]}
  - id: "11.1.1.4.2"
    title: Linear vibration
    role: condition
    key: linear_vibration
    summary: Largest rms linear vibration of the test site in each axis over a frequency band.
    blanks:
      - {key: limit, name: "rms linear vibration", kind: value, units: [m/s^2, g], open_unit: true}
      - {key: band, name: "frequency band", kind: range, units: [Hz]}
  - id: "11.1.1.4.3"
    title: Angular vibration
    role: condition
    key: angular_vibration
    summary: Largest rms angular vibration of the test site about each axis over a frequency band.
    blanks:
      - {key: limit, name: "rms angular vibration", kind: value, units: [rad/s^2], open_unit: true}
      - {key: band, name: "frequency band", kind: range, units: [Hz]}
  - {id: "11.1.2", title: "Installation conditions", role: heading, key: installation}
  - {id: "11.1.2.1", title: "Thermal conditions", role: condition, key: thermal, summary: "Temperature rate of change that defines thermal equilibrium.", blanks: [{key: rate_limit, name: "thermal rate of change", kind: value, units: [degC/min]}]}
  - {id: "11.1.2.2", title: "Mechanical conditions", role: condition, key: mechanical, summary: "Alignment of the IRA to the test fixture kept under all test conditions.", blanks: [{key: alignment, name: "IRA to fixture alignment", kind: value, units: [arcsec, urad]}]}
  - {id: "11.1.3", title: "Electrical excitation and load conditions", role: heading, key: electrical}
  - {id: "11.1.3.1", title: "Input excitation", role: condition, key: input_excitation, summary: "Source impedance, voltage, frequency, ripple and currents of each supply."}
  - {id: "11.1.3.2", title: "Output signals", role: condition, key: output_signals, summary: "Output loads or logic devices driven during tests."}
  - {id: "11.1.3.3", title: "Electrical connections and phasing", role: condition, key: connections, summary: "Schematic with the connections and phasing used in tests.", blanks: [{key: schematic, name: "schematic diagram", kind: drawing-reference}]}
  - {id: "11.1.4", title: "Turn-on procedure", role: condition, key: turn_on, summary: "Sequence that brings the gyro to operating condition.", blanks: [{key: sequence, name: "turn-on sequence", kind: text}]}
  - {id: "11.1.5", title: "Turn-off procedure", role: condition, key: turn_off, summary: "Sequence that turns the gyro off.", blanks: [{key: sequence, name: "turn-off sequence", kind: text}]}
  - {id: "11.2", title: "Standard operating and test equipment", role: heading, key: equipment}
  - {id: "11.2.1", title: "General requirements", role: equipment, key: general, summary: "Accuracy, stabilization and protective limits of the test equipment and fixture."}
  - {id: "11.2.2", title: "Standard operating equipment", role: equipment, key: operating, summary: "Equipment and software that operate the gyro in every test.", blanks: [{key: list, name: "standard operating equipment", kind: text}]}
  - {id: "11.2.3", title: "Test equipment", role: equipment, key: test, summary: "Equipment that stimulates or measures the gyro.", blanks: [{key: list, name: "test equipment", kind: text}]}
  - {id: "11.2.4", title: "Test software", role: equipment, key: software, summary: "Software that controls the test equipment.", blanks: [{key: list, name: "test software", kind: text}]}

  - {id: "12", title: "Test procedures", role: heading}
  - {id: "12.1", title: "Examination of product—mechanical", role: procedure, summary: "Visual and dimensional inspection against the mechanical requirements.", blanks: [{key: results.requirement, name: "requirement met", kind: clause-reference}]}
  - {id: "12.2", title: "Examination of product—electrical", role: procedure}
  - {id: "12.2.1", title: "Insulation resistance", role: procedure}
  - {id: "12.2.1.1", title: "Purpose of insulation resistance test", role: procedure-purpose}
  - {id: "12.2.1.2", title: "Insulation resistance test—equipment", role: procedure-equipment}
  - id: "12.2.1.3"
    title: Insulation resistance test—setup and procedure
    role: setup
    blanks:
      - {key: setup.voltage, name: "dc test voltage", kind: tolerance, units: [V], tolerance_units: [V]}
      - {key: setup.duration, name: "application time", kind: tolerance, units: [s], tolerance_units: [s]}
  - {id: "12.2.1.4", title: "Insulation resistance test—results", role: results, blanks: [{key: results.requirement, name: "requirement met", kind: clause-reference}]}
  - {id: "12.2.2", title: "Impedance", role: procedure}
  - {id: "12.2.2.1", title: "Purpose of impedance test", role: procedure-purpose}
  - {id: "12.2.2.2", title: "Impedance test—equipment", role: procedure-equipment}
  - id: "12.2.2.3"
    title: Impedance test—setup and procedure
    role: setup
    blanks:
      - {key: setup.temperature_clause, name: "clause giving the test temperature", kind: clause-reference}
      - {key: setup.impedances_clause, name: "clause listing the impedances", kind: clause-reference}
      - {key: setup.duration, name: "uninterrupted test current time", kind: tolerance, units: [s], tolerance_units: [s]}
  - {id: "12.2.2.4", title: "Impedance test—results", role: results, blanks: [{key: results.requirement, name: "requirement met", kind: clause-reference}]}
  - {id: "12.2.3", title: "Dielectric strength", role: procedure}
  - {id: "12.2.3.1", title: "Purpose of dielectric strength test", role: procedure-purpose}
  - {id: "12.2.3.2", title: "Dielectric strength test—equipment", role: procedure-equipment}
  - id: "12.2.3.3"
    title: Dielectric strength test—setup and procedure
    role: setup
    blanks:
      - {key: setup.voltage, name: "rms test voltage", kind: tolerance, units: [V], tolerance_units: [V]}
      - {key: setup.frequency, name: "test frequency", kind: value, units: [Hz]}
      - {key: setup.ramp_rate, name: "voltage rise rate", kind: value, units: [V/s]}
      - {key: setup.duration, name: "hold time", kind: value, units: [s]}
  - {id: "12.2.3.4", title: "Dielectric strength—test results", role: results, blanks: [{key: results.requirement, name: "requirement met", kind: clause-reference}]}
  - {id: "12.2.4", title: "ESD withstand capability", role: procedure}
  - {id: "12.2.4.1", title: "Purpose of ESD withstand capability test", role: procedure-purpose}
  - {id: "12.2.4.2", title: "ESD withstand capability test—equipment", role: procedure-equipment}
  - {id: "12.2.4.3", title: "ESD withstand capability test—set-up and procedure", role: setup}
  - {id: "12.2.4.4", title: "ESD withstand capability test—test results", role: results, blanks: [{key: esd.results.requirement, name: "requirement met", kind: clause-reference}]}
  - {id: "12.3", title: "Leak test", role: procedure}
  - {id: "12.3.1", title: "Purpose of leak test", role: procedure-purpose}
  - {id: "12.3.2", title: "Leak test—equipment", role: procedure-equipment}
  - id: "12.3.3"
    title: Leak test—setup and procedure
    role: setup
    blanks:
      - {key: setup.pressure, name: "vacuum enclosure pressure", kind: tolerance, units: [Pa], open_unit: true, tolerance_units: [Pa], open_tolerance_unit: true}
      - {key: setup.temperature, name: "gyro temperature", kind: tolerance, units: [degC], tolerance_units: [degC]}
  - {id: "12.3.4", title: "Leak test—results", role: results, blanks: [{key: results.requirement, name: "requirement met", kind: clause-reference}]}
  - {id: "12.4", title: "Input power", role: procedure}
  - {id: "12.4.1", title: "Purpose of input power test", role: procedure-purpose}
  - {id: "12.4.2", title: "Input power test—equipment", role: procedure-equipment}
  - {id: "12.4.3", title: "Input power test—setup and procedure", role: setup, blanks: [{key: setup.power_clause, name: "clause specifying the applied power", kind: clause-reference}]}
  - {id: "12.4.4", title: "Input power test—results", role: results, blanks: [{key: results.requirement, name: "requirement met", kind: clause-reference}]}
  - {id: "12.5", title: "Turn-on time", role: procedure}
  - {id: "12.5.1", title: "Purpose of turn-on time test", role: procedure-purpose}
  - {id: "12.5.2", title: "Turn-on time test—equipment", role: procedure-equipment}
  - id: "12.5.3"
    title: Turn-on time test—setup and procedure
    role: setup
    blanks:
      - {key: setup.alignment, name: "IRA to table axis alignment", kind: value, units: [mrad], open_unit: true}
      - {key: setup.table_rate, name: "table rate", kind: value, units: [rad/s], open_unit: true}
  - id: "12.5.4"
    title: Turn-on time test — results
    role: results
    blanks:
      - {key: results.rate_tolerance, name: "indicated rate tolerance", kind: value, units: [rad/s], open_unit: true}
      - {key: results.requirement, name: "requirement met", kind: clause-reference}
  - {id: "12.6", title: "Warm-up time", role: procedure}
  - {id: "12.6.1", title: "Purpose of warm-up time test", role: procedure-purpose}
  - {id: "12.6.2", title: "Warm-up time test—equipment", role: procedure-equipment}
  - id: "12.6.3"
    title: Warm-up time test—setup and procedure
    role: setup
    blanks:
      - {key: setup.starting_conditions, name: "starting conditions", kind: text}
      - {key: setup.starting_sequence, name: "starting sequence", kind: text}
      - {key: setup.duration, name: "recording time", kind: value, units: [s], open_unit: true}
  - {id: "12.6.4", title: "Warm-up time test—results", role: results, blanks: [{key: results.requirement, name: "requirement met", kind: clause-reference}]}
  - {id: "12.7", title: "Polarity", role: procedure}
  - {id: "12.7.1", title: "Purpose of polarity test", role: procedure-purpose, blanks: [{key: ira_clause, name: "clause defining the IRA", kind: clause-reference}]}
  - {id: "12.7.2", title: "Polarity test—equipment", role: procedure-equipment}
  - {id: "12.7.3", title: "Polarity test—setup and procedure", role: setup, blanks: [{key: setup.table_rate, name: "table rate", kind: value, units: [rad/s], open_unit: true}]}
  - {id: "12.7.4", title: "Polarity test — results", role: results, blanks: [{key: results.requirement, name: "requirement met", kind: clause-reference}]}
  - {id: "12.8", title: "Operating temperature test series", role: procedure}
  - {id: "12.8.1", title: "Temperature sensor characteristics", role: procedure}
  - {id: "12.8.1.1", title: "Purpose of temperature sensor characteristics test", role: procedure-purpose}
  - {id: "12.8.1.2", title: "Temperature sensor characteristics test—equipment", role: procedure-equipment}
  - id: "12.8.1.3"
    title: Temperature sensor characteristics test—setup and procedure
    role: setup
    blanks:
      - {key: setup.stabilization, name: "non-operating stabilization time", kind: value, units: [h], open_unit: true}
      - {key: setup.temperatures.0, name: "chamber temperature", kind: tolerance, units: [degC], tolerance_units: [degC]}
      - {key: setup.sensor_power, name: "largest sensor power", kind: value, units: [W]}
  - id: "12.8.1.4"
    title: Temperature sensor characteristics test—results
    role: results
    blanks:
      - {key: results.output_requirement, name: "requirement on the sensor output", kind: clause-reference}
      - {key: results.scale_factor_requirement, name: "requirement on the sensor scale factor", kind: clause-reference}
  - {id: "12.8.2", title: "Operating temperature", role: procedure}
  - {id: "12.8.2.1", title: "Purpose of operating temperature test", role: procedure-purpose}
  - {id: "12.8.2.2", title: "Operating temperature test—equipment", role: procedure-equipment}
  - id: "12.8.2.3"
    title: Operating temperature test—setup and procedure
    role: setup
    blanks:
      - {key: setup.stabilization, name: "stabilization time", kind: value, units: [h], open_unit: true}
      - {key: setup.chamber_rate, name: "chamber temperature rate", kind: value, units: [degC/min]}
  - {id: "12.8.2.4", title: "Operating temperature test—results", role: results, blanks: [{key: results.requirement, name: "requirement met", kind: clause-reference}]}

  - {id: "12.9", title: "Gyro scale factor test series", role: procedure}
  - {id: "12.9.1", title: "Purpose of gyro scale factor test series", role: procedure-purpose}
  - {id: "12.9.2", title: "Gyro scale factor test series—equipment", role: procedure-equipment}
  - {id: "12.9.3", title: "Gyro scale factor test series—setup and procedure", role: setup, summary: "How the scale factor series is set up and run."}
  - id: "12.9.3.1"
    title: Gyro scale factor and gyro scale factor errors
    role: setup
    summary: Rate-table alignment and the tabulation of input rates, directions, revolutions and measurements.
    blanks:
      - {key: setup.table_vertical, name: "table axis to vertical alignment", kind: value, units: [mrad], open_unit: true}
      - {key: setup.alignment, name: "IRA to table axis alignment", kind: value, units: [mrad], open_unit: true}
      - {key: setup.rates.0.input_rate, name: "nominal input rate", kind: value, units: [deg/s, rad/s], open_unit: true}
      - {key: setup.rates.0.direction, name: "direction", kind: choice, choices: [positive, negative]}
      - {key: setup.rates.0.revolutions, name: "total number of revolutions", kind: value}
      - {key: setup.rates.0.measurements, name: "number of measurements at the rate", kind: value}
  - {id: "12.9.3.2", title: "Gyro scale factor sensitivities", role: setup, summary: "Repetitions of the scale factor test under environmental changes."}
  - id: "12.9.3.2.1"
    title: Temperature
    role: setup
    under: ["6.6.9.3.1"]
    summary: Temperatures and dwell at which the scale factor test is repeated.
    blanks:
      - {key: setup.temperatures.0, name: "test temperature", kind: tolerance, units: [degC], tolerance_units: [degC]}
      - {key: setup.dwell, name: "minimum dwell", kind: value, units: [h], open_unit: true}
  - id: "12.9.3.2.2"
    title: Acceleration
    role: setup
    under: ["6.6.9.3.2"]
    summary: Tilts of the table axis from vertical at which the scale factor test is repeated.
    blanks:
      - {key: setup.tilts.0, name: "table axis angle to vertical", kind: value, units: [deg]}
      - {key: setup.tilt_tolerance, name: "tilt tolerance", kind: value, units: [mrad]}
  - {id: "12.9.3.2.3", title: "Other sensitivities", role: setup, summary: "Further conditions (supply variations) under which the scale factor test is repeated."}
  - {id: "12.9.4", title: "Gyro scale factor test series—results", role: results, summary: "How the scale factor series is reduced."}
  - {id: "12.9.4.1", title: "Gyro scale factor", role: results, summary: "Least-squares slope of output against input rate after zero-rate correction.", blanks: [{key: results.requirement, name: "requirement met", kind: clause-reference}]}
  - {id: "12.9.4.2", title: "Gyro scale factor errors", role: results, summary: "Reduction of the scale factor errors."}
  - {id: "12.9.4.2.1", title: "Linearity error", role: results, summary: "Residuals of the least-squares fit at each input.", blanks: [{key: results.requirement, name: "requirement met", kind: clause-reference}]}
  - {id: "12.9.4.2.2", title: "Asymmetry", role: results, summary: "Difference of the positive and negative scale factors over their mean magnitude.", blanks: [{key: results.requirement, name: "requirement met", kind: clause-reference}]}
  - {id: "12.9.4.2.3", title: "Repeatability", role: results, summary: "Spread of the scale factor between runs.", blanks: [{key: results.requirement, name: "requirement met", kind: clause-reference}]}
  - {id: "12.9.4.2.4", title: "Stability", role: results, summary: "Variation of the scale factor during continuous operation.", blanks: [{key: results.requirement, name: "requirement met", kind: clause-reference}]}
  - {id: "12.9.4.2.5", title: "Hysteresis", role: results, summary: "Scale factor hysteresis in temperature and rate.", blanks: [{key: results.requirement, name: "requirement met", kind: clause-reference}]}
  - {id: "12.9.4.3", title: "Gyro scale factor sensitivities", role: results, summary: "Reduction of the sensitivities after applying any supplied compensation model."}
  - {id: "12.9.4.3.1", title: "Temperature", role: results, summary: "Largest scale factor change over the temperature range divided by that range.", blanks: [{key: results.requirement, name: "requirement met", kind: clause-reference}]}
  - {id: "12.9.4.3.2", title: "Acceleration", role: results, summary: "Largest scale factor change over the acceleration range divided by that range.", blanks: [{key: results.requirement, name: "requirement met", kind: clause-reference}]}
  - {id: "12.9.4.3.3", title: "Other sensitivities", role: results, summary: "Reduction of any further scale factor sensitivity."}

  - {id: "12.10", title: "Input rate limits test", role: procedure}
  - {id: "12.10.1", title: "Purpose of input rate limits test", role: procedure-purpose}
  - {id: "12.10.2", title: "Input rate limits test—equipment", role: procedure-equipment}
  - {id: "12.10.3", title: "Input rate limits test—setup and procedure", role: setup, blanks: [{key: setup.rate_limits_clause, name: "clause giving the input rate limits", kind: clause-reference}]}
  - id: "12.10.4"
    title: Input rate limit test—results
    role: results
    blanks:
      - {key: results.maximum_rate_clause, name: "clause giving the maximum input rate", kind: clause-reference}
      - {key: results.requirement, name: "linearity requirement met", kind: clause-reference}

  - {id: "12.11", title: "Drift rate test series", role: procedure}
  - {id: "12.11.1", title: "Purpose of drift rate test series", role: procedure-purpose}
  - {id: "12.11.2", title: "Drift rate test series—equipment", role: procedure-equipment}
  - {id: "12.11.3", title: "Drift rate test series—setup and procedure", role: setup, summary: "How the drift rate series is set up and run."}
  - id: "12.11.3.1"
    title: Bias, random and measurement noise
    role: setup
    summary: Orientation of the gyro, record length and sample interval of the static drift run.
    blanks:
      - {key: setup.axis, name: "axis oriented", kind: choice, choices: [ira, xra, yra]}
      - {key: setup.orientation, name: "orientation", kind: choice, choices: [vertical, horizontal, polar], open_choice: true}
      - {key: setup.alignment, name: "orientation tolerance", kind: value, units: [mrad], open_unit: true}
      - {key: setup.duration, name: "record length", kind: value, units: [h], open_unit: true}
      - {key: setup.sample_interval, name: "sample interval", kind: value, units: [s], open_unit: true}
  - id: "12.11.3.2"
    title: Repeatability
    role: setup
    under: ["6.6.11.1.1"]
    summary: How many times the static drift run is repeated and under which conditions.
    blanks:
      - {key: setup.repetitions, name: "number of repetitions", kind: value}
      - {key: setup.conditions_clause, name: "clause giving the conditions", kind: clause-reference}
  - {id: "12.11.3.3", title: "Environmentally sensitive drift", role: setup, summary: "Drift runs under changed environments."}
  - id: "12.11.3.3.1"
    title: Temperature
    role: setup
    under: ["6.6.11.1.2"]
    summary: Temperatures at which the static drift run is performed.
    blanks:
      - {key: setup.temperature.first, name: "first stabilization temperature", kind: tolerance, units: [degC], tolerance_units: [degC], required: "when:stated:5.3.3.1.2.b"}
      - {key: setup.temperature.additional.0, name: "additional temperature", kind: tolerance, units: [degC], tolerance_units: [degC], required: "when:stated:5.3.3.1.2.b"}
  - id: "12.11.3.3.2"
    title: Temperature ramp
    role: setup
    under: ["6.6.11.1.2"]
    summary: Stabilization, ramp end temperature and ramp rate of the temperature-ramp drift run.
    blanks:
      - {key: setup.ramp.stabilization, name: "stabilization time", kind: value, units: [min], required: "when:stated:5.3.3.1.2.d"}
      - {key: setup.ramp.start, name: "start temperature", kind: tolerance, units: [degC], tolerance_units: [degC], required: "when:stated:5.3.3.1.2.d"}
      - {key: setup.ramp.end, name: "ramp end temperature", kind: value, units: [degC], required: "when:stated:5.3.3.1.2.d"}
      - {key: setup.ramp.rate, name: "ramp rate", kind: value, units: [degC/min], required: "when:stated:5.3.3.1.2.d"}
  - {id: "12.11.3.3.3", title: "Other sensitivities", role: setup, summary: "Drift runs under further conditions (supply variations)."}
  - {id: "12.11.4", title: "Drift rate test series—results", role: results, summary: "Least squares and Allan variance (or PSD) reduction of the drift data."}
  - {id: "12.11.4.1", title: "Bias and random", role: results, summary: "Reduction of the static drift run into bias, noise and random drift coefficients."}
  - {id: "12.11.4.1.1", title: "Bias, DF", role: results, summary: "Mean drift rate after warm-up with the earth rate component removed.", blanks: [{key: results.requirement, name: "requirement met", kind: clause-reference}]}
  - {id: "12.11.4.1.2", title: "Random, DR", role: results, summary: "Noise from the PSD, and N, B, K, R, Q from a fit to the Allan variance.", blanks: [{key: results.requirement, name: "requirement met", kind: clause-reference}]}
  - {id: "12.11.4.2", title: "Repeatability", role: results, summary: "Spread of the bias between repeated runs.", blanks: [{key: results.requirement, name: "requirement met", kind: clause-reference}]}
  - {id: "12.11.4.3", title: "Environmentally sensitive drift", role: results, summary: "Reduction of the environmental drift runs after applying any supplied bias model."}
  - {id: "12.11.4.3.1", title: "Temperature", role: results, summary: "Least-squares slope of bias over the test temperatures.", blanks: [{key: results.temperature.requirement, name: "requirement met", kind: clause-reference}]}
  - {id: "12.11.4.3.2", title: "Temperature ramp", role: results, summary: "Largest bias change divided by the temperature ramp rate.", blanks: [{key: results.ramp.requirement, name: "requirement met", kind: clause-reference}]}
  - {id: "12.11.4.3.3", title: "Other sensitivities", role: results, summary: "Reduction of any further drift sensitivity."}

  - {id: "12.12", title: "Input axis alignment", role: procedure}
  - {id: "12.12.1", title: "Purpose of input axis alignment test", role: procedure-purpose}
  - {id: "12.12.2", title: "Input axis alignment test—equipment", role: procedure-equipment}
  - {id: "12.12.3", title: "Input axis alignment test—setup and procedure", role: setup, summary: "How the alignment test is set up and run."}
  - id: "12.12.3.1"
    title: Input axis alignment
    role: setup
    summary: Fixture alignment, table rates and revolutions in the two gyro orientations.
    blanks:
      - {key: setup.alignment, name: "IRA perpendicularity to the table axis", kind: value, units: [mrad], open_unit: true}
      - {key: setup.table_rate, name: "positive table rate", kind: tolerance, units: [rad/s], open_unit: true, tolerance_units: [rad/s], open_tolerance_unit: true}
      - {key: setup.revolutions, name: "number of revolutions", kind: value}
      - {key: setup.rate_match, name: "negative rate magnitude match", kind: value, units: [rad/s], open_unit: true}
  - id: "12.12.3.2"
    title: Repeatability
    role: setup
    under: ["6.6.12.2"]
    summary: How many times the alignment test is repeated and under which conditions.
    blanks:
      - {key: setup.repetitions, name: "number of repetitions", kind: value}
      - {key: setup.conditions_clause, name: "clause giving the conditions", kind: clause-reference}
  - {id: "12.12.4", title: "Input axis alignment test—results", role: results, summary: "How the alignment data are reduced."}
  - {id: "12.12.4.1", title: "Alignment of the IA to the IRA", role: results, summary: "Misalignment from positive and negative rate outputs and the scale factor of 12.9.4.1.", blanks: [{key: results.requirement, name: "requirement met", kind: clause-reference}]}
  - {id: "12.12.4.2", title: "Repeatability", role: results, summary: "Agreement of the repeated misalignment results.", blanks: [{key: results.requirement, name: "requirement met", kind: clause-reference}]}

  - {id: "12.13", title: "Angle storage", role: procedure}
  - {id: "12.13.1", title: "Normal operation angle storage", role: procedure, summary: "Angle storage test within the operating environment (force-rebalance, pickoff signal available)."}
  - {id: "12.13.1.1", title: "Purpose of normal operation angle storage test", role: procedure-purpose}
  - {id: "12.13.1.2", title: "Normal operation angle storage test—equipment", role: procedure-equipment}
  - {id: "12.13.1.3", title: "Normal operation angle storage test—setup and procedure", role: setup, blanks: [{key: setup.environment_clause, name: "clause giving the operating limits", kind: clause-reference}]}
  - {id: "12.13.1.4", title: "Normal operation angle storage test—results", role: results, blanks: [{key: results.requirement, name: "requirement met", kind: clause-reference}]}
  - {id: "12.13.2", title: "Over-range operation angle storage", role: procedure, summary: "Angle storage test beyond the operating limits (force-rebalance, pickoff signal available)."}
  - {id: "12.13.2.1", title: "Purpose of over-range operation angle storage test", role: procedure-purpose}
  - {id: "12.13.2.2", title: "Over-range operation angle storage test—equipment", role: procedure-equipment}
  - {id: "12.13.2.3", title: "Over-range operating angle storage test—setup and procedure", role: setup, blanks: [{key: setup.environment_clause, name: "clause giving the operating limits", kind: clause-reference}]}
  - {id: "12.13.2.4", title: "Over-range operating angle storage test—results", role: results, blanks: [{key: results.requirement, name: "requirement met", kind: clause-reference}]}
  - {id: "12.13.3", title: "Across power interrupt angle storage", role: procedure, summary: "Angle error across a power interrupt (force-rebalance and whole angle)."}
  - {id: "12.13.3.1", title: "Purpose of across power interrupt angle storage test", role: procedure-purpose}
  - {id: "12.13.3.2", title: "Across power interrupt angle storage test—equipment", role: procedure-equipment}
  - id: "12.13.3.3"
    title: Across power interrupt angle storage test—setup and procedure
    role: setup
    blanks:
      - {key: setup.environment_clause, name: "clause giving the operating limits", kind: clause-reference}
      - {key: setup.interrupt_clause, name: "clause giving the interrupt time", kind: clause-reference}
  - id: "12.13.3.4"
    title: Across power interrupt angle storage test—results
    role: results
    blanks:
      - {key: results.whole_angle_requirement, name: "accuracy requirement (whole angle mode)", kind: clause-reference}
      - {key: results.force_rebalance_requirement, name: "accuracy requirement (force-rebalance mode)", kind: clause-reference}

  - {id: "12.14", title: "Run-down time", role: procedure, summary: "Run-down test; needs access to the amplitude control loop inputs."}
  - {id: "12.14.1", title: "Purpose of run-down time test", role: procedure-purpose}
  - {id: "12.14.2", title: "Run-down time test—equipment", role: procedure-equipment}
  - {id: "12.14.3", title: "Run-down time test—setup and procedure", role: setup}
  - {id: "12.14.4", title: "Run-down time test—results", role: results, blanks: [{key: results.requirement, name: "requirement met", kind: clause-reference}]}

  - {id: "12.15", title: "Transfer function", role: procedure}
  - {id: "12.15.1", title: "Purpose", role: procedure-purpose}
  - {id: "12.15.2", title: "Test equipment", role: procedure-equipment}
  - {id: "12.15.3", title: "Test setup and procedure", role: setup, blanks: [{key: setup.alignment, name: "IRA to table axis alignment", kind: value, units: [mrad], open_unit: true}]}
  - {id: "12.15.4", title: "Test results", role: results, blanks: [{key: results.requirement, name: "requirement met", kind: clause-reference}]}

  - {id: "12.16", title: "Generated fields", role: procedure}
  - {id: "12.16.1", title: "Electromagnetic interference", role: procedure, summary: "Emission test outlined by the writer (MIL-STD-462 is a common reference)."}
  - {id: "12.16.1.1", title: "Purpose", role: procedure-purpose, blanks: [{key: purpose, name: "purpose", kind: text}]}
  - {id: "12.16.1.2", title: "Test equipment", role: procedure-equipment, blanks: [{key: equipment, name: "test equipment", kind: text}]}
  - {id: "12.16.1.3", title: "Test setup and procedure", role: setup, blanks: [{key: setup.procedure, name: "setup and procedure", kind: text}]}
  - {id: "12.16.1.4", title: "Test results", role: results, blanks: [{key: results.requirement, name: "requirement met", kind: clause-reference}]}
  - {id: "12.16.2", title: "Acoustic noise", role: procedure, summary: "Acoustic emission test outlined by the writer (MIL-STD-740 is a common reference)."}
  - {id: "12.16.2.1", title: "Purpose", role: procedure-purpose, blanks: [{key: purpose, name: "purpose", kind: text}]}
  - {id: "12.16.2.2", title: "Test equipment", role: procedure-equipment, blanks: [{key: equipment, name: "test equipment", kind: text}]}
  - {id: "12.16.2.3", title: "Test setup and procedures", role: setup, blanks: [{key: setup.procedure, name: "setup and procedure", kind: text}]}
  - {id: "12.16.2.4", title: "Test results", role: results, blanks: [{key: results.requirement, name: "requirement met", kind: clause-reference}]}

  - {id: "12.17", title: "Environment test series", role: procedure, summary: "The outline every environmental test (6.6.17.x) follows, usually citing an environmental test standard."}
  - {id: "12.17.1", title: "Name of test", role: procedure, summary: "One environmental test; its outline blanks sit under each tests.environment.<environment> node."}
  - {id: "12.17.1.1", title: "Purpose", role: procedure-purpose, under: ["6.6.17.*"], summary: "Why the environmental test is run.", blanks: [{key: purpose, name: "purpose", kind: text}]}
  - {id: "12.17.1.2", title: "Test equipment", role: procedure-equipment, under: ["6.6.17.*"], summary: "Equipment of the environmental test.", blanks: [{key: equipment, name: "test equipment", kind: text}]}
  - {id: "12.17.1.3", title: "Test setup and procedure", role: setup, under: ["6.6.17.*"], summary: "Setup and procedure of the environmental test (or the test standard it cites).", blanks: [{key: setup.procedure, name: "setup and procedure", kind: text}]}
  - {id: "12.17.1.4", title: "Test results", role: results, under: ["6.6.17.*"], summary: "Requirement the environmental test result must meet.", blanks: [{key: results.requirement, name: "requirement met", kind: clause-reference}]}

  - {id: "12.18", title: "Life tests", role: procedure}
  - {id: "12.18.1", title: "Non-operating", role: procedure, summary: "Storage or dormant life test with scale factor and bias checked before and after."}
  - {id: "12.18.1.1", title: "Purpose", role: procedure-purpose}
  - {id: "12.18.1.2", title: "Test equipment", role: procedure-equipment}
  - id: "12.18.1.3"
    title: Test setup and procedure
    role: setup
    blanks:
      - {key: setup.storage_period, name: "storage period", kind: value, units: [days, months, years]}
      - {key: setup.dormant_period, name: "dormancy period", kind: value, units: [days, months, years]}
  - {id: "12.18.1.4", title: "Test results", role: results, blanks: [{key: results.requirement, name: "requirement met", kind: clause-reference}]}
  - {id: "12.18.2", title: "Operating", role: procedure, summary: "Operating life test with periodic scale factor and bias checks."}
  - {id: "12.18.2.1", title: "Purpose", role: procedure-purpose}
  - {id: "12.18.2.2", title: "Test equipment", role: procedure-equipment}
  - id: "12.18.2.3"
    title: Test setup and procedure
    role: setup
    blanks:
      - {key: setup.cycles_clause, name: "clause giving the on-off cycles", kind: clause-reference}
      - {key: setup.check_interval, name: "interval between checks", kind: value, units: [h, days]}
      - {key: setup.duration, name: "test duration", kind: value, units: [months, years]}
      - {key: setup.completion_clause, name: "clause whose requirements end the test", kind: clause-reference}
  - {id: "12.18.2.4", title: "Test results", role: results, blanks: [{key: results.requirement, name: "requirement met", kind: clause-reference}]}
  - {id: "12.19", title: "Reliability tests", role: procedure}
  - {id: "12.19.1", title: "Purpose", role: procedure-purpose}
  - {id: "12.19.2", title: "Test equipment", role: procedure-equipment}
  - {id: "12.19.3", title: "Test setup and procedure", role: setup, blanks: [{key: setup.cycles_clause, name: "clause giving the on-off cycles", kind: clause-reference}]}
  - {id: "12.19.4", title: "Test results", role: results, blanks: [{key: results.requirement, name: "requirement met", kind: clause-reference}]}
