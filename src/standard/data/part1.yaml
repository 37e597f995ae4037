# IEEE Std 1431-2004, Part I (specification format), clauses 3 to 8.
# Each clause: id, title, role; `key` (node key below the nearest enclosing clause that has a node) or
# `path` (absolute node path); `summary` (this project's words); `blanks`, each with a `key` relative
# to the clause node (or an absolute `path`), kind, units (canonical ASCII), tolerance_units, open_unit,
# open_tolerance_unit, choices, open_choice, required (when a release needs the blank: always, the
# default; one-of:<group>; if-stated; when:<path>=<choices>, when:<path>!=<choices> or
# when:stated:<clauses>). 6.6 test methods name their clause-12 `procedure`.
# See src/standard/mod.rs for the meaning of each field.
clauses:
  - id: "3"
    title: Purpose
    role: purpose
    summary: The system the gyro is a sensor in (an inertial measurement unit or any other).
    sentence: "The gyro is a sensor in the following system: {document.application}."
    blanks:
      - {path: document.application, name: "application", kind: text}

  - {id: "4", title: "Applicable documents", role: heading, path: documents, summary: "Documents that form part of the specification; the specification governs in a conflict."}
  - {id: "4.1", title: "Specifications", role: heading, key: specifications}
  - id: "4.1.1"
    title: Government
    role: document
    key: government
    summary: Government specifications the specification refers to (number, title, date, revision).
    sentence: "{list.0.number}, {list.0.title}, issued {list.0.date}, revision {list.0.revision}."
    blanks: &document_list
      - {key: list.0.number, name: "identification number", kind: text}
      - {key: list.0.title, name: "title", kind: text}
      - {key: list.0.date, name: "date of issue", kind: text}
      - {key: list.0.revision, name: "revision letter", kind: text}
  - {id: "4.1.2", title: "Industry/technical", role: document, key: industry, summary: "Industry and technical specifications referred to.", sentence: "{list.0.number}, {list.0.title}, issued {list.0.date}, revision {list.0.revision}.", blanks: *document_list}
  - {id: "4.1.3", title: "Company", role: document, key: company, summary: "Company specifications referred to.", sentence: "{list.0.number}, {list.0.title}, issued {list.0.date}, revision {list.0.revision}.", blanks: *document_list}
  - {id: "4.2", title: "Standards", role: heading, key: standards}
  - {id: "4.2.1", title: "Government", role: document, key: government, summary: "Government standards referred to (sampling, EMI, power quality, reliability, environmental test methods).", sentence: "{list.0.number}, {list.0.title}, issued {list.0.date}, revision {list.0.revision}.", blanks: *document_list}
  - {id: "4.2.2", title: "Industry/technical", role: document, key: industry, summary: "Industry standards referred to (terminology, ESD, EMC).", sentence: "{list.0.number}, {list.0.title}, issued {list.0.date}, revision {list.0.revision}.", blanks: *document_list}
  - {id: "4.2.3", title: "Company", role: document, key: company, summary: "Company standards referred to.", sentence: "{list.0.number}, {list.0.title}, issued {list.0.date}, revision {list.0.revision}.", blanks: *document_list}
  - {id: "4.3", title: "Drawings", role: heading, key: drawings}
  - {id: "4.3.1", title: "Government", role: document, key: government, summary: "Government drawings referred to.", sentence: "{list.0.number}, {list.0.title}, issued {list.0.date}, revision {list.0.revision}.", blanks: *document_list}
  - {id: "4.3.2", title: "Industry/technical", role: document, key: industry, summary: "Industry drawings referred to.", sentence: "{list.0.number}, {list.0.title}, issued {list.0.date}, revision {list.0.revision}.", blanks: *document_list}
  - {id: "4.3.3", title: "Company", role: document, key: company, summary: "Company drawings referred to (outline, interface control).", sentence: "{list.0.number}, {list.0.title}, issued {list.0.date}, revision {list.0.revision}.", blanks: *document_list}
  - {id: "4.4", title: "Bulletins", role: heading, key: bulletins}
  - {id: "4.4.1", title: "Government", role: document, key: government, summary: "Government bulletins referred to.", sentence: "{list.0.number}, {list.0.title}, issued {list.0.date}, revision {list.0.revision}.", blanks: *document_list}
  - {id: "4.4.2", title: "Industry/technical", role: document, key: industry, summary: "Industry bulletins referred to.", sentence: "{list.0.number}, {list.0.title}, issued {list.0.date}, revision {list.0.revision}.", blanks: *document_list}
  - {id: "4.4.3", title: "Company", role: document, key: company, summary: "Company bulletins referred to.", sentence: "{list.0.number}, {list.0.title}, issued {list.0.date}, revision {list.0.revision}.", blanks: *document_list}
  - {id: "4.5", title: "Other publications", role: document, key: other, summary: "Any other publication the specification refers to.", sentence: "{list.0.number}, {list.0.title}, issued {list.0.date}, revision {list.0.revision}.", blanks: *document_list}

  - {id: "5", title: "Requirement", role: heading, path: requirements, summary: "The requirements the gyro shall meet."}
  - id: "5.1"
    title: Description
    role: requirement
    path: gyro
    summary: The kind of resonant structure and the major components of the gyro.
    sentence: "The gyro shall be built as follows: {resonator_structure}"
    blanks:
      - {key: resonator_structure, name: "resonant mode structure", kind: text}
  - {id: "5.2", title: "General requirements", role: heading, key: general}
  - {id: "5.2.1", title: "Precedence", role: requirement, key: precedence, summary: "Order of precedence of purchase agreement, this specification and other documents.", sentence: "Where the purchase agreement, this specification and the documents it names disagree, they shall take precedence in the order stated here."}
  - {id: "5.2.2", title: "Deliverables", role: requirement, key: deliverables, summary: "What is delivered with the gyro (its measured data such as bias and scale factor)."}
  - {id: "5.2.3", title: "Other", role: requirement, key: other, summary: "Any further general requirement."}

  - id: "5.3"
    title: Performance
    role: requirement
    key: performance
    summary: Performance limits include manufacturing, test and environmental errors; exceptions are named here.
    sentence: "The performance limits of 5.3 include every error of manufacture, test and environment, except those named in clause {exceptions_clause}."
    blanks:
      - {key: exceptions_clause, name: "clause listing environmental exceptions", kind: clause-reference}
  - id: "5.3.1"
    title: Input rate limits
    role: requirement
    path: requirements.input_rate_limits
    summary: The largest positive and negative input rates the gyro measures to specification (one item per range).
    sentence: "Input rates from {ranges.0.negative} to {ranges.0.positive} shall be measured to the requirements of this specification."
    blanks:
      - {key: ranges.0.positive, name: "positive limit", kind: value, units: [deg/s, rad/s]}
      - {key: ranges.0.negative, name: "negative limit", kind: value, units: [deg/s, rad/s]}
  - id: "5.3.2"
    title: Gyro scale factor
    role: requirement
    path: requirements.scale_factor
    summary: Nominal scale factor and its tolerance, per input range if they differ.
    sentence: "The scale factor shall be {ranges.0.nominal}."
    blanks:
      - {key: ranges.0.nominal, name: "scale factor", kind: tolerance, units: ["(deg/s)/V", "(deg/s)/Hz"], dimension_of: ["(deg/s)/V", "(deg/s)/Hz", "(deg/h)/LSB", "deg/LSB"], inverse: true, open_unit: true, tolerance_units: [ppm, "%"], open_tolerance_unit: true}
  - {id: "5.3.2.1", title: "Gyro scale factor errors", role: requirement, key: errors, summary: "Limits on the deviations of the scale factor from its nominal value."}
  - id: "5.3.2.1.1"
    title: Linearity error
    role: requirement
    key: linearity
    summary: Largest residual from a straight-line fit, relative to full scale and/or to output.
    sentence: "The linearity error shall not exceed[ {of_full_scale} of full scale][ and {of_output} of output] ({statistic})."
    blanks:
      - {key: of_full_scale, name: "linearity error of full scale", kind: value, units: [ppm, "%"], required: "one-of:linearity"}
      - {key: of_output, name: "linearity error of output", kind: value, units: [ppm, "%"], required: "one-of:linearity"}
      - {key: statistic, name: "statistic", kind: statistic, choices: [maximum, 1-sigma], open_choice: true}
  - id: "5.3.2.1.2"
    title: Asymmetry error
    role: requirement
    key: asymmetry
    summary: Largest difference between the scale factors for positive and negative rates, relative to their mean magnitude.
    sentence: "The scale factor asymmetry shall not exceed {limit}."
    blanks:
      - {key: limit, name: "asymmetry limit", kind: value, units: [ppm, "%"]}
  - id: "5.3.2.1.3"
    title: Repeatability
    role: requirement
    key: repeatability
    summary: Scale factor change between periods of operation under the same conditions.
    sentence: "From one period of operation to the next under the same conditions, the scale factor shall repeat within {limit} ({statistic})[, the periods being separated by: {conditions}]."
    blanks:
      - {key: limit, name: "repeatability", kind: value, units: [ppm, "%"]}
      - {key: statistic, name: "statistic", kind: statistic, choices: [maximum-spread, 1-sigma], open_choice: true}
      - {key: conditions, name: "conditions between the periods of operation", kind: text, required: if-stated}
  - id: "5.3.2.1.4"
    title: Stability
    role: requirement
    key: stability
    summary: Scale factor variation during a stated time of continuous operation.
    sentence: "Over {period} of continuous operation, the scale factor shall stay within {limit} ({statistic})."
    blanks:
      - {key: limit, name: "stability", kind: value, units: [ppm, "%"]}
      - {key: statistic, name: "statistic", kind: statistic, choices: [maximum-spread, 1-sigma], open_choice: true}
      - {key: period, name: "period of operation", kind: value, units: [h, days], open_unit: true}
  - id: "5.3.2.1.5"
    title: Hysteresis
    role: requirement
    key: hysteresis
    summary: Scale factor hysteresis over a temperature cycle and over an input-rate cycle.
    sentence: "The scale factor hysteresis shall not exceed {temperature.limit} over a temperature cycle across {temperature.range}, nor {rate.limit} over an input rate cycle to {rate.input_range}."
    blanks:
      - {key: temperature.limit, name: "temperature hysteresis", kind: value, units: [ppm]}
      - {key: temperature.range, name: "temperature range", kind: range, units: [degC]}
      - {key: rate.limit, name: "rate hysteresis", kind: value, units: [ppm]}
      - {key: rate.input_range, name: "input range", kind: value, units: [deg/s, rad/s]}
  - {id: "5.3.2.1.6", title: "Other errors", role: requirement, key: other, summary: "Further scale factor errors (ratiometric deviation, periodic whole-angle errors)."}
  - {id: "5.3.2.2", title: "Gyro scale factor sensitivities", role: requirement, key: sensitivities, summary: "Limits on scale factor changes caused by the environment."}
  - id: "5.3.2.2.1"
    title: Temperature
    role: requirement
    key: temperature
    summary: Largest scale factor change from its value at a reference temperature over a temperature range.
    sentence: "Across {range}, the scale factor shall not differ by more than {limit} from its value at {reference_temperature}."
    blanks:
      - {key: limit, name: "scale factor change", kind: value, units: [ppm]}
      - {key: reference_temperature, name: "reference temperature", kind: value, units: [degC]}
      - {key: range, name: "temperature range", kind: range, units: [degC]}
  - id: "5.3.2.2.2"
    title: Acceleration, Sa
    role: requirement
    key: acceleration
    summary: Largest scale factor change under a constant acceleration along any axis.
    sentence: "Under a constant acceleration of {acceleration} along any axis, the scale factor shall not change by more than {limit}."
    blanks:
      - {key: limit, name: "scale factor change", kind: value, units: [ppm]}
      - {key: acceleration, name: "acceleration", kind: value, units: [m/s^2]}
  - {id: "5.3.2.2.3", title: "Other sensitivities", role: requirement, key: other, summary: "Further scale factor sensitivities (supply, temperature rate or gradient, vibration, magnetic field ...)."}

  - {id: "5.3.3", title: "Drift rate, D", role: requirement, path: requirements.drift_rate, summary: "Limits on the drift rate, systematic and random."}
  - id: "5.3.3.1"
    title: Systematic drift rate
    role: requirement
    key: systematic
    summary: Whether the drift limits apply uncompensated, compensated inside the gyro, or after external compensation.
    sentence: "The drift rate limits of 5.3.3.1 apply with this compensation: {compensation}."
    blanks:
      - {key: compensation, name: "compensation", kind: choice, choices: [not-compensated, internal, external]}
  - id: "5.3.3.1.1"
    title: Bias, DF
    role: requirement
    path: requirements.drift_rate.bias
    summary: Bias limit, with its long-term trend and its run-to-run repeatability.
    sentence: "a) The bias shall stay within {sign}{limit}[; its trend shall not exceed {trend.limit} over {trend.period}|; with no trend stated, this limit holds between calibrations and over the gyro's life]. b) From run to run the bias shall repeat within {repeatability.limit} ({repeatability.statistic})[, the runs being separated by: {repeatability.conditions}]."
    blanks:
      - {key: limit, name: "bias", kind: value, units: [deg/h, deg/s, rad/s]}
      - {key: sign, name: "sign of the bias limit", kind: choice, choices: [plus-minus], open_choice: true}
      - {key: trend.limit, name: "trend", kind: value, units: ["(deg/h)/h"], open_unit: true, required: if-stated}
      - {key: trend.period, name: "trend period", kind: value, units: [h], open_unit: true, required: if-stated}
      - {key: repeatability.limit, name: "bias repeatability", kind: value, units: [deg/h], open_unit: true}
      - {key: repeatability.statistic, name: "repeatability statistic", kind: statistic, choices: [peak-to-peak, 1-sigma], open_choice: true}
      - {key: repeatability.conditions, name: "conditions between the repeated runs", kind: text, required: if-stated}
  - {id: "5.3.3.1.2", title: "Environmentally sensitive drift rate, E", role: requirement, path: requirements.drift_rate.environmental, summary: "Limits on drift rate changes caused by the environment."}
  - id: "5.3.3.1.2.a"
    title: Drift rate acceleration sensitivity, Da
    role: requirement
    key: acceleration
    summary: Largest drift rate change under a constant acceleration along any axis.
    sentence: "Under a constant acceleration of {acceleration} along any axis, the drift rate shall not change by more than {limit}."
    blanks:
      - {key: limit, name: "drift rate change", kind: value, units: [deg/h], open_unit: true}
      - {key: acceleration, name: "acceleration", kind: value, units: [m/s^2]}
  - id: "5.3.3.1.2.b"
    title: Drift rate temperature sensitivity, DT
    role: requirement
    key: temperature
    summary: Largest drift rate change per degree of temperature.
    sentence: "The drift rate temperature sensitivity shall not exceed {limit}."
    blanks:
      - {key: limit, name: "temperature sensitivity", kind: value, units: ["(deg/h)/degC"], open_unit: true}
  - id: "5.3.3.1.2.c"
    title: Drift rate temperature gradient sensitivity
    role: requirement
    key: temperature_gradient
    summary: Largest drift rate change per unit of temperature gradient in any axis.
    sentence: "The drift rate sensitivity to a temperature gradient along any axis shall not exceed {limit}."
    blanks:
      - {key: limit, name: "temperature gradient sensitivity", kind: value, units: ["(deg/h)/(degC/m)"], open_unit: true}
  - id: "5.3.3.1.2.d"
    title: Drift rate temperature ramp sensitivity
    role: requirement
    key: temperature_ramp
    summary: Largest drift rate change per unit rate of temperature change.
    sentence: "The drift rate sensitivity to the rate of change of temperature shall not exceed {limit}."
    blanks:
      - {key: limit, name: "temperature ramp sensitivity", kind: value, units: ["(deg/h)/(degC/s)"], open_unit: true}
  - id: "5.3.3.1.2.e"
    title: Temperature hysteresis
    role: requirement
    key: temperature_hysteresis
    summary: Largest drift rate change after a thermal loop over a temperature range.
    sentence: "After a thermal loop across {range}, the drift rate shall not have changed by more than {limit}."
    blanks:
      - {key: range, name: "temperature range", kind: range, units: [degC]}
      - {key: limit, name: "drift rate change", kind: value, units: [deg/h], open_unit: true}
  - id: "5.3.3.1.2.f"
    title: Vibration induced coning, Dc
    role: requirement
    key: coning
    summary: Drift rate sensitivity to random vibration near any eigenfrequency (coning).
    sentence: "The drift rate sensitivity to random vibration near any eigenfrequency (coning) shall not exceed {limit}."
    blanks: &vibration_sensitivity
      - {key: limit, name: "vibration sensitivity", kind: value, units: ["(deg/h)/((m/s^2)^2/Hz)", "(deg/h)/(g^2/Hz)"], open_unit: true}
  - {id: "5.3.3.1.2.g", title: "Vibration induced electronics saturation (open loop mode)", role: requirement, key: difference_frequency, summary: "Drift rate sensitivity to random vibration near the difference between the eigenfrequencies (open loop).", sentence: "In open loop mode, the drift rate sensitivity to random vibration near the difference of the eigenfrequencies shall not exceed {limit}.", blanks: [{key: limit, name: "vibration sensitivity", kind: value, units: ["(deg/h)/((m/s^2)^2/Hz)", "(deg/h)/(g^2/Hz)"], open_unit: true, required: "when:gyro.mode=open-loop"}]}
  - {id: "5.3.3.1.2.h", title: "Vibration sensitivity at drive frequency (open loop mode)", role: requirement, key: drive_frequency, summary: "Drift rate sensitivity to random vibration near the drive frequency (open loop).", sentence: "In open loop mode, the drift rate sensitivity to random vibration near the drive frequency shall not exceed {limit}.", blanks: [{key: limit, name: "vibration sensitivity", kind: value, units: ["(deg/h)/((m/s^2)^2/Hz)", "(deg/h)/(g^2/Hz)"], open_unit: true, required: "when:gyro.mode=open-loop"}]}
  - {id: "5.3.3.1.2.i", title: "Vibration sensitivity at pickoff frequency (open loop mode)", role: requirement, key: pickoff_frequency, summary: "Drift rate sensitivity to random vibration near the pickoff frequency (open loop).", sentence: "In open loop mode, the drift rate sensitivity to random vibration near the pickoff frequency shall not exceed {limit}.", blanks: [{key: limit, name: "vibration sensitivity", kind: value, units: ["(deg/h)/((m/s^2)^2/Hz)", "(deg/h)/(g^2/Hz)"], open_unit: true, required: "when:gyro.mode=open-loop"}]}
  - {id: "5.3.3.1.2.j", title: "Vibration sensitivity at eigenfrequencies", role: requirement, key: eigenfrequencies, summary: "Drift rate sensitivity to random vibration near a structural resonance.", sentence: "The drift rate sensitivity to random vibration near a structural resonance shall not exceed {limit}.", blanks: *vibration_sensitivity}
  - {id: "5.3.3.1.2.k", title: "Vibration sensitivity at operating frequency with cross axis input", role: requirement, key: cross_axis, summary: "Drift rate sensitivity to vibration near the pickoff frequency combined with a cross-axis rate.", sentence: "The drift rate sensitivity to vibration near the pickoff frequency combined with a cross-axis rate shall not exceed {limit}.", blanks: *vibration_sensitivity}
  - id: "5.3.3.1.2.l"
    title: Vibration sensitivity with pickoff asymmetry
    role: requirement
    key: pickoff_asymmetry
    summary: Noise added by broadband vibration through pickoff asymmetry (angle random walk open loop, angle white noise whole angle).
    sentence: "Broadband vibration acting through pickoff asymmetry shall add[ no more than {open_loop.limit} of angle random walk over {open_loop.frequency_range} in open loop][, and no more than {whole_angle.limit} of angle white noise over {whole_angle.frequency_range} in whole-angle mode]."
    blanks:
      - {key: open_loop.limit, name: "angle random walk sensitivity (open loop)", kind: value, units: ["(deg/sqrt(h))/((m/s^2)/sqrt(Hz))", "(deg/sqrt(h))/(g/sqrt(Hz))"], open_unit: true, required: "when:gyro.mode=open-loop"}
      - {key: open_loop.frequency_range, name: "vibration frequency range (open loop)", kind: range, units: [Hz], required: "when:gyro.mode=open-loop"}
      - {key: whole_angle.limit, name: "angle white noise sensitivity (whole angle)", kind: value, units: ["(deg/sqrt(Hz))/((m/s^2)/sqrt(Hz))", "(deg/sqrt(Hz))/(g/sqrt(Hz))"], open_unit: true, required: "when:gyro.mode=whole-angle"}
      - {key: whole_angle.frequency_range, name: "vibration frequency range (whole angle)", kind: range, units: [Hz], required: "when:gyro.mode=whole-angle"}
  - {id: "5.3.3.1.2.m", title: "Other sensitivities", role: requirement, key: other, summary: "Further drift rate sensitivities (input power frequency, voltage, ripple, current)."}
  - {id: "5.3.3.2", title: "Random drift rate, DR", role: requirement, path: requirements.drift_rate.random, summary: "Limits on the Allan-variance noise coefficients of the drift rate."}
  - {id: "5.3.3.2.a", title: "Angle random walk coefficient, N", role: requirement, key: angle_random_walk, summary: "Largest angle random walk (rate white noise) coefficient.", sentence: "The angle random walk coefficient N shall not exceed {limit}.", blanks: [{key: limit, name: "N", kind: value, units: [deg/sqrt(h)]}]}
  - {id: "5.3.3.2.b", title: "Bias instability coefficient, B", role: requirement, key: bias_instability, summary: "Largest bias instability coefficient.", sentence: "The bias instability coefficient B shall not exceed {limit}.", blanks: [{key: limit, name: "B", kind: value, units: [deg/h]}]}
  - {id: "5.3.3.2.c", title: "Rate random walk coefficient, K", role: requirement, key: rate_random_walk, summary: "Largest rate random walk coefficient.", sentence: "The rate random walk coefficient K shall not exceed {limit}.", blanks: [{key: limit, name: "K", kind: value, units: ["(deg/h)/sqrt(h)"]}]}
  - {id: "5.3.3.2.d", title: "Ramp coefficient, R", role: requirement, key: ramp, summary: "Largest rate ramp coefficient.", sentence: "The rate ramp coefficient R shall not exceed {limit}.", blanks: [{key: limit, name: "R", kind: value, units: ["(deg/h)/h"]}]}
  - {id: "5.3.3.2.e", title: "Quantization noise coefficient, Q", role: requirement, key: quantization, summary: "Largest quantization noise coefficient (digital outputs only).", sentence: "The quantization noise coefficient Q shall not exceed {limit}.", blanks: [{key: limit, name: "Q", kind: value, units: [arcsec, urad], required: "when:gyro.output!=analog|ratiometric"}]}
  - id: "5.3.3.2.f"
    title: Markov noise
    role: requirement
    key: markov
    summary: Largest amplitude of correlated (Markov) noise and its correlation time.
    sentence: "Correlated (Markov) drift noise shall have an amplitude coefficient qc of at most {amplitude}, with a time constant Tc of {time_constant}."
    blanks:
      - {key: amplitude, name: "amplitude coefficient qc", kind: value, units: ["(deg/h)/sqrt(h)"]}
      - {key: time_constant, name: "time constant Tc", kind: value, units: [h]}

  - {id: "5.3.4", title: "Input axis alignment", role: requirement, path: requirements.input_axis_alignment, summary: "Limits on the misalignment of the input axis."}
  - id: "5.3.4.1"
    title: IA misalignment
    role: requirement
    key: misalignment
    summary: Largest angle between the input axis and the input reference axis.
    sentence: "The input axis shall lie within {limit} of the input reference axis."
    blanks:
      - {key: limit, name: "misalignment", kind: value, units: [arcsec, urad]}
  - id: "5.3.4.2"
    title: IA misalignment repeatability
    role: requirement
    key: repeatability
    summary: Misalignment change between periods of operation or remountings.
    sentence: "The input axis misalignment shall repeat within {limit} ({statistic})[ between runs separated by: {conditions}]."
    blanks:
      - {key: limit, name: "misalignment repeatability", kind: value, units: [arcsec, urad]}
      - {key: statistic, name: "statistic", kind: statistic, choices: [maximum-spread, 1-sigma], open_choice: true}
      - {key: conditions, name: "conditions between the repeated runs", kind: text, required: if-stated}
  - {id: "5.3.4.3", title: "IA alignment sensitivities", role: requirement, key: sensitivities, summary: "Misalignment changes caused by temperature, gradients, acceleration, vibration and other environments."}
  - id: "5.3.5"
    title: Operating temperature
    role: requirement
    path: requirements.operating_temperature
    summary: Controlled operating temperature of a temperature-controlled gyro.
    sentence: "A temperature-controlled gyro shall operate at {value}."
    blanks:
      - {key: value, name: "operating temperature", kind: tolerance, units: [degC], tolerance_units: [degC]}
  - {id: "5.3.6", title: "Activation time", role: requirement, path: requirements.activation_time, summary: "How soon after power the output is usable and meets its performance."}
  - id: "5.3.6.1"
    title: Turn-on time
    role: requirement
    key: turn_on
    summary: Time after power until the output is within a stated error of a known input rate.
    sentence: "Within {time} of power being applied, the output shall be within {accuracy} of a known input rate of {input_rate}."
    blanks:
      - {key: accuracy, name: "output accuracy", kind: value, units: [deg/s, "%"], open_unit: true}
      - {key: input_rate, name: "input rate", kind: value, units: [deg/s]}
      - {key: time, name: "turn-on time", kind: value, units: [s], open_unit: true}
  - id: "5.3.6.2"
    title: Warm-up time
    role: requirement
    key: warm_up
    summary: Longest time after power until the gyro meets its performance.
    sentence: "No later than {time} after power is applied, the gyro shall meet its performance requirements."
    blanks:
      - {key: time, name: "warm-up time", kind: value, units: [s], open_unit: true}
  - {id: "5.3.7", title: "Angle storage", role: requirement, path: requirements.angle_storage, summary: "Angle held by the resonator dynamics in normal, over-range and power-interrupt operation."}
  - {id: "5.3.7.1", title: "Normal operation", role: requirement, key: normal_operation, summary: "Largest angle stored in normal operation.", sentence: "In normal operation the stored angle shall not exceed {limit}.", blanks: [{key: limit, name: "maximum stored angle", kind: value, units: [deg]}]}
  - {id: "5.3.7.2", title: "Over-range operation", role: requirement, key: over_range, summary: "Least angle storage for an over-range rate pulse.", sentence: "For an over-range rate pulse the gyro shall store at least {minimum} of angle.", blanks: [{key: minimum, name: "minimum angle storage", kind: value, units: [deg]}]}
  - id: "5.3.7.3"
    title: Across power interrupt
    role: requirement
    key: power_interrupt
    summary: Largest angle error caused by a power interruption of stated length.
    sentence: "A power interruption of {interruption} shall cause an angle error of no more than {limit}."
    blanks:
      - {key: interruption, name: "interruption time", kind: value, units: [ms]}
      - {key: limit, name: "angle error", kind: value, units: [deg], open_unit: true}
  - {id: "5.3.8", title: "Run-down time", role: requirement, path: requirements.run_down_time, summary: "Shortest time the resonator keeps vibrating after its drive is removed.", sentence: "Once its drive is removed, the resonator shall keep vibrating for at least {minimum}.", blanks: [{key: minimum, name: "run-down time", kind: value, units: [s]}]}
  - {id: "5.3.9", title: "Output signal polarities", role: requirement, path: requirements.polarities, summary: "Sign conventions of the input axis and of the output signals."}
  - {id: "5.3.9.1", title: "Input axis", role: requirement, key: input_axis, summary: "Drawing or figure that defines the positive input axis.", sentence: "The positive direction of the input axis is defined in {drawing}.", blanks: [{key: drawing, name: "drawing or figure", kind: drawing-reference}]}
  - {id: "5.3.9.2", title: "Output signals", role: requirement, key: output_signals, summary: "Drawing or figure that defines the output signal polarity.", sentence: "The polarity of the output signals is defined in {drawing}.", blanks: [{key: drawing, name: "drawing or figure", kind: drawing-reference}]}
  - {id: "5.3.10", title: "Mechanical isolation", role: requirement, path: requirements.mechanical_isolation, summary: "Isolation needed against vibration sensitivity and emitted vibration."}
  - {id: "5.3.11", title: "Transfer function", role: requirement, path: requirements.transfer_function, summary: "Figure bounding the gain and phase of the rate response versus frequency.", sentence: "The gain and phase of the rate response shall stay within the bounds of {figure}.", blanks: [{key: figure, name: "limit figure", kind: drawing-reference}]}
  - {id: "5.3.12", title: "Reference constants", role: reference-constant, path: requirements.reference_constants, summary: "Nominal design constants listed for reference only."}
  - {id: "5.3.12.1", title: "Drive frequency", role: reference-constant, key: drive_frequency, summary: "Nominal frequency of the driven mode.", sentence: "The nominal drive frequency is {nominal} (for reference; not verified by test).", blanks: [{key: nominal, name: "nominal drive frequency", kind: value, units: [Hz]}]}
  - {id: "5.3.12.2", title: "Sense frequency", role: reference-constant, key: sense_frequency, summary: "Nominal frequency of the sense (pickoff) mode.", sentence: "The nominal sense frequency is {nominal} (for reference; not verified by test).", blanks: [{key: nominal, name: "nominal sense frequency", kind: value, units: [Hz]}]}
  - {id: "5.3.12.3", title: "Other resonances", role: reference-constant, key: other_resonances, summary: "Nominal frequencies of other structural resonances.", sentence: "A structural resonance at {list.0.frequency} (nominal, for reference).", blanks: [{key: list.0.frequency, name: "resonance frequency", kind: value, units: [Hz]}]}
  - {id: "5.3.12.4", title: "Pickoff orientation", role: reference-constant, key: pickoff_orientation, summary: "Angle between the drive and pickoff axes.", sentence: "The drive and pickoff axes are {angle} apart (nominal, for reference).", blanks: [{key: angle, name: "drive-pickoff separation", kind: value, units: [deg]}]}

  - {id: "5.4", title: "Mechanical requirements", role: requirement, path: requirements.mechanical, summary: "Mechanical characteristics of the gyro."}
  - {id: "5.4.1", title: "Exterior surface", role: requirement, key: exterior_surface, summary: "Surface finish, workmanship and processing."}
  - {id: "5.4.2", title: "Outline and mounting dimensions", role: requirement, key: outline, summary: "Drawing or figure with the outline, mounting dimensions and mounting surface accuracy.", sentence: "The outline, the mounting dimensions and the accuracy of the mounting surface are given in {drawing}.", blanks: [{key: drawing, name: "drawing or figure", kind: drawing-reference}]}
  - id: "5.4.3"
    title: Gyro axes
    role: requirement
    key: axes
    summary: How the case reference axes are located (index type) and the drawing defining the IRA.
    sentence: "The case reference axes are located by a {index} index, and the input reference axis is defined in {drawing}."
    blanks:
      - {key: index, name: "reference index", kind: choice, choices: [notch, pin, scribe-line], open_choice: true}
      - {key: drawing, name: "drawing or figure", kind: drawing-reference}
  - {id: "5.4.4", title: "Weight", role: requirement, key: weight, summary: "Mass of the gyro with the parts it includes.", sentence: "The gyro shall weigh {value}.", blanks: [{key: value, name: "weight", kind: tolerance, dimension_of: [kg], units: [g], open_unit: true, tolerance_units: [g], open_tolerance_unit: true}]}
  - id: "5.4.5"
    title: Seal
    role: requirement
    key: seal
    summary: Largest equivalent helium leak rate under a stated pressure, temperature and time.
    sentence: "The equivalent helium leak rate shall not exceed {leak_rate} under a pressure of {pressure} at a gyro temperature of {temperature}, applied for at least {duration}."
    blanks:
      - {key: leak_rate, name: "helium leak rate", kind: value, units: [cm^3/s], open_unit: true}
      - {key: pressure, name: "pressure", kind: tolerance, units: [Pa], tolerance_units: [Pa]}
      - {key: temperature, name: "gyro temperature", kind: tolerance, units: [degC], tolerance_units: [degC]}
      - {key: duration, name: "minimum duration", kind: value, units: [min]}
  - id: "5.4.6"
    title: Identification of product
    role: requirement
    key: identification
    summary: Where and how the gyro is marked, and the drawing of its axes marking.
    sentence: "The gyro shall be marked as shown in {drawing}, with its axes identified as shown in {axes_marking}."
    blanks:
      - {key: drawing, name: "marking drawing", kind: drawing-reference}
      - {key: axes_marking, name: "axes identification drawing or figure", kind: drawing-reference}
  - {id: "5.4.7", title: "Acoustic noise", role: requirement, key: acoustic_noise, summary: "The standard the gyro's acoustic emissions conform to.", sentence: "The gyro's acoustic emissions shall conform to {standard}.", blanks: [{key: standard, name: "acoustic noise standard", kind: text}]}

  - {id: "5.5", title: "Electrical interface requirements", role: requirement, path: requirements.electrical, summary: "Electrical characteristics of the gyro."}
  - {id: "5.5.1", title: "Schematic", role: requirement, key: schematic, summary: "Interface control drawing with test points and pin functions."}
  - {id: "5.5.2", title: "Impedances", role: requirement, key: impedances, summary: "Impedances of the gyro circuits.", sentence: "The impedances of the gyro circuits shall be {value}.", blanks: [{key: value, name: "impedance", kind: value, units: [ohm]}]}
  - {id: "5.5.3", title: "Input power", role: requirement, key: input_power, summary: "Largest input power, with supply frequency, voltage, ripple and currents.", sentence: "The input power shall not exceed {limit}.", blanks: [{key: limit, name: "input power", kind: value, units: [W]}]}
  - {id: "5.5.4", title: "Test points", role: requirement, key: test_points, summary: "Signals brought out for monitoring and testing."}
  - {id: "5.5.5", title: "Grounding", role: requirement, key: grounding, summary: "Isolation and grounding of returns, shields and chassis."}
  - id: "5.5.6"
    title: Output signals
    role: requirement
    key: output_signals
    summary: Type and characteristics of the output signals, with the Figure 2 wave shape of pulse outputs.
    sentence: "The pulse output shall have the Figure 2 wave shape within these limits: steady low voltage V1 between {wave_shape.v1.minimum} and {wave_shape.v1.maximum}, overshoot V2 at most {wave_shape.v2.maximum}, undershoot V3 at least {wave_shape.v3.minimum}, steady high voltage V4 between {wave_shape.v4.minimum} and {wave_shape.v4.maximum}, low-voltage transient V5 at most {wave_shape.v5.maximum}; rise time tr between {wave_shape.tr.minimum} and {wave_shape.tr.maximum}, fall time tf between {wave_shape.tf.minimum} and {wave_shape.tf.maximum}, turn-on transient t1 between {wave_shape.t1.minimum} and {wave_shape.t1.maximum}, high-voltage time t2 between {wave_shape.t2.minimum} and {wave_shape.t2.maximum}, ratio t1/t2 at most {wave_shape.t1_t2.maximum}, period T between {wave_shape.period.minimum} and {wave_shape.period.maximum}, and duty cycle t2/T between {wave_shape.t2_period.minimum} and {wave_shape.t2_period.maximum}."
    blanks:
      - {key: wave_shape.v1.maximum, name: "V1 steady state low voltage maximum", kind: value, units: [V], required: "when:gyro.output=incremental-angle|frequency"}
      - {key: wave_shape.v1.minimum, name: "V1 steady state low voltage minimum", kind: value, units: [V], required: "when:gyro.output=incremental-angle|frequency"}
      - {key: wave_shape.v2.maximum, name: "V2 overshoot voltage maximum", kind: value, units: [V], required: "when:gyro.output=incremental-angle|frequency"}
      - {key: wave_shape.v3.minimum, name: "V3 undershoot voltage minimum", kind: value, units: [V], required: "when:gyro.output=incremental-angle|frequency"}
      - {key: wave_shape.v4.maximum, name: "V4 steady state high voltage maximum", kind: value, units: [V], required: "when:gyro.output=incremental-angle|frequency"}
      - {key: wave_shape.v4.minimum, name: "V4 steady state high voltage minimum", kind: value, units: [V], required: "when:gyro.output=incremental-angle|frequency"}
      - {key: wave_shape.v5.maximum, name: "V5 maximum low voltage transient maximum", kind: value, units: [V], required: "when:gyro.output=incremental-angle|frequency"}
      - {key: wave_shape.tr.maximum, name: "tr rise time maximum", kind: value, units: [s], required: "when:gyro.output=incremental-angle|frequency"}
      - {key: wave_shape.tr.minimum, name: "tr rise time minimum", kind: value, units: [s], required: "when:gyro.output=incremental-angle|frequency"}
      - {key: wave_shape.tf.maximum, name: "tf fall time maximum", kind: value, units: [s], required: "when:gyro.output=incremental-angle|frequency"}
      - {key: wave_shape.tf.minimum, name: "tf fall time minimum", kind: value, units: [s], required: "when:gyro.output=incremental-angle|frequency"}
      - {key: wave_shape.t1.maximum, name: "t1 turn-on transient time maximum", kind: value, units: [s], required: "when:gyro.output=incremental-angle|frequency"}
      - {key: wave_shape.t1.minimum, name: "t1 turn-on transient time minimum", kind: value, units: [s], required: "when:gyro.output=incremental-angle|frequency"}
      - {key: wave_shape.t2.maximum, name: "t2 high voltage on time maximum", kind: value, units: [s], required: "when:gyro.output=incremental-angle|frequency"}
      - {key: wave_shape.t2.minimum, name: "t2 high voltage on time minimum", kind: value, units: [s], required: "when:gyro.output=incremental-angle|frequency"}
      - {key: wave_shape.t1_t2.maximum, name: "t1/t2 ratio of turn-on transient to high voltage on time maximum", kind: value, units: ["1", "%"], open_unit: true, required: "when:gyro.output=incremental-angle|frequency"}
      - {key: wave_shape.period.maximum, name: "T waveform period maximum", kind: value, units: [s], required: "when:gyro.output=incremental-angle|frequency"}
      - {key: wave_shape.period.minimum, name: "T waveform period minimum", kind: value, units: [s], required: "when:gyro.output=incremental-angle|frequency"}
      - {key: wave_shape.t2_period.maximum, name: "t2/T duty cycle maximum", kind: value, units: ["1", "%"], open_unit: true, required: "when:gyro.output=incremental-angle|frequency"}
      - {key: wave_shape.t2_period.minimum, name: "t2/T duty cycle minimum", kind: value, units: ["1", "%"], open_unit: true, required: "when:gyro.output=incremental-angle|frequency"}
  - id: "5.5.7"
    title: Temperature sensors
    role: requirement
    key: temperature_sensors
    summary: Output, self-heating and scale factor of the built-in temperature sensors.
    sentence: "Each temperature sensor shall read {output} over the operating range, raise the temperature by no more than {self_heating} through self-heating, and have a {scale_factor_sign} scale factor of {scale_factor}."
    blanks:
      - {key: output, name: "sensor output over the operating range", kind: tolerance, units: [V], open_unit: true, tolerance_units: [V], open_tolerance_unit: true}
      - {key: self_heating, name: "self-heating temperature rise", kind: value, units: [degC]}
      - {key: scale_factor_sign, name: "sign of the sensor scale factor", kind: choice, choices: [positive, negative]}
      - {key: scale_factor, name: "sensor scale factor", kind: tolerance, units: [V/degC], open_unit: true, tolerance_units: [V/degC], open_tolerance_unit: true}
  - id: "5.5.8"
    title: Insulation resistance
    role: requirement
    key: insulation_resistance
    summary: Least insulation resistance between isolated circuits and case, at a stated dc voltage and time.
    sentence: "The insulation resistance between isolated circuits and the case shall be at least {minimum} with {voltage} dc applied for {duration}."
    blanks:
      - {key: minimum, name: "insulation resistance", kind: value, units: [Mohm]}
      - {key: voltage, name: "dc test voltage", kind: tolerance, units: [V], tolerance_units: [V]}
      - {key: duration, name: "application time", kind: tolerance, units: [s], tolerance_units: [s]}
  - id: "5.5.9"
    title: Dielectric strength
    role: requirement
    key: dielectric_strength
    summary: Largest leakage current under a stated ac voltage, frequency and time.
    sentence: "With {voltage} rms at {frequency} applied for {duration}, the leakage current shall not exceed {leakage_current}."
    blanks:
      - {key: leakage_current, name: "leakage current", kind: value, units: [nA]}
      - {key: voltage, name: "rms test voltage", kind: tolerance, units: [V], tolerance_units: [V]}
      - {key: frequency, name: "test frequency", kind: value, units: [Hz]}
      - {key: duration, name: "application time", kind: tolerance, units: [s], tolerance_units: [s]}
  - {id: "5.5.10", title: "Electromagnetic interference", role: requirement, key: electromagnetic_interference, summary: "The standard the electromagnetic emissions and susceptibility conform to.", sentence: "Electromagnetic emissions and susceptibility shall conform to {standard}.", blanks: [{key: standard, name: "EMI standard", kind: text}]}
  - id: "5.5.11"
    title: Electrostatic discharge (ESD)
    role: requirement
    key: esd
    summary: The ESD immunity standard, the discharge model and level applied to any surface.
    sentence: "The gyro shall withstand electrostatic discharge to {standard}, at {level} ({model}), on any surface."
    blanks:
      - {key: standard, name: "ESD standard", kind: text}
      - {key: level, name: "discharge level", kind: value, units: [V], open_unit: true}
      - {key: model, name: "discharge model", kind: choice, choices: [discharge-level, human-body-model, machine-model]}

  - {id: "5.6", title: "Environmental requirements", role: requirement, path: requirements.environmental, summary: "The environments the gyro meets its requirements in, or survives."}
  - {id: "5.6.1", title: "Storage", role: requirement, key: storage, summary: "Environments of storage after which all requirements are met (levels chosen in 5.6.4)."}
  - {id: "5.6.2", title: "Transport", role: requirement, key: transport, summary: "Environments of transport, packaged per clause 7, after which all requirements are met."}
  - {id: "5.6.3", title: "Operation", role: requirement, key: operation, summary: "The operating and survival environment sets."}
  - {id: "5.6.3.1", title: "Operating environment", role: requirement, key: operating, summary: "Environments during which all requirements are met, except those with stated degraded performance.", sentence: "All requirements shall be met in the operating environment, except in these environments, where the degraded performance stated applies: {degraded_environments}", blanks: [{key: degraded_environments, name: "environments with degraded performance", kind: text}]}
  - {id: "5.6.3.2", title: "Survival environment, operating", role: requirement, key: survival_operating, summary: "Environments the operating (not in use) gyro survives."}
  - {id: "5.6.3.3", title: "Survival environment, non-operating", role: requirement, key: survival_non_operating, summary: "Environments the non-operating gyro survives."}
  - {id: "5.6.4", title: "Environments", role: heading, key: environments, summary: "The menu of environments; each level item names the sets (5.6.1 to 5.6.3.3) it applies to."}
  - {id: "5.6.4.1", title: "Vibration", role: environment, key: vibration, summary: "Vibration axes, directions, spectra and durations."}
  - id: "5.6.4.1.1"
    title: Linear vibration
    role: environment
    key: linear
    summary: Sinusoidal linear vibration displacement and acceleration over frequency bands, sweep rate and exposure.
    sentence: "For {levels.0.applies_to}: sinusoidal linear vibration of {levels.0.displacement} double amplitude over {levels.0.displacement_band} and {levels.0.acceleration} peak over {levels.0.acceleration_band}, swept at {levels.0.sweep_rate} per octave, for {levels.0.exposure}."
    blanks:
      - &applies_to {key: levels.0.applies_to, name: "environment sets this level applies to", kind: choice, choices: [storage, transport, operating, survival-operating, survival-non-operating]}
      - {key: levels.0.displacement, name: "double amplitude", kind: value, units: [cm], open_unit: true}
      - {key: levels.0.displacement_band, name: "double amplitude frequency band", kind: range, units: [Hz]}
      - {key: levels.0.acceleration, name: "peak acceleration", kind: value, units: [m/s^2, g]}
      - {key: levels.0.acceleration_band, name: "acceleration frequency band", kind: range, units: [Hz]}
      - {key: levels.0.sweep_rate, name: "sweep rate (minutes per octave)", kind: value, units: [min]}
      - {key: levels.0.exposure, name: "exposure time", kind: value, units: [min], open_unit: true}
  - id: "5.6.4.1.2"
    title: Angular vibration
    role: environment
    key: angular
    summary: Sinusoidal angular vibration over a frequency band, sweep rate and exposure.
    sentence: "For {levels.0.applies_to}: sinusoidal angular vibration of {levels.0.acceleration} peak over {levels.0.band}, swept at {levels.0.sweep_rate} per octave, for {levels.0.exposure}."
    blanks:
      - *applies_to
      - {key: levels.0.acceleration, name: "peak angular acceleration", kind: value, units: [rad/s^2], open_unit: true}
      - {key: levels.0.band, name: "frequency band", kind: range, units: [Hz]}
      - {key: levels.0.sweep_rate, name: "sweep rate (minutes per octave)", kind: value, units: [min]}
      - {key: levels.0.exposure, name: "exposure time", kind: value, units: [min], open_unit: true}
  - id: "5.6.4.2"
    title: Mechanical shock
    role: environment
    key: mechanical_shock
    summary: Peak shock, wave shape, duration and number of shocks.
    sentence: "For {levels.0.applies_to}: {levels.0.count} shocks of {levels.0.peak} peak, {levels.0.wave_shape} wave shape, lasting {levels.0.duration}."
    blanks:
      - *applies_to
      - {key: levels.0.peak, name: "peak acceleration", kind: value, units: [m/s^2, g]}
      - {key: levels.0.wave_shape, name: "wave shape", kind: text}
      - {key: levels.0.duration, name: "duration", kind: value, units: [ms]}
      - {key: levels.0.count, name: "number of shocks", kind: value}
  - {id: "5.6.4.3", title: "Acceleration", role: environment, key: acceleration, summary: "Axes and directions of sustained acceleration."}
  - id: "5.6.4.3.1"
    title: Linear acceleration
    role: environment
    key: linear
    summary: Sustained linear acceleration and its exposure time.
    sentence: "For {levels.0.applies_to}: a sustained linear acceleration of {levels.0.acceleration} for {levels.0.exposure}."
    blanks:
      - *applies_to
      - {key: levels.0.acceleration, name: "acceleration", kind: value, units: [m/s^2, g]}
      - {key: levels.0.exposure, name: "exposure time", kind: value, units: [min], open_unit: true}
  - id: "5.6.4.3.2"
    title: Angular acceleration
    role: environment
    key: angular
    summary: Sustained angular acceleration and its exposure time.
    sentence: "For {levels.0.applies_to}: a sustained angular acceleration of {levels.0.acceleration} for {levels.0.exposure}."
    blanks:
      - *applies_to
      - {key: levels.0.acceleration, name: "angular acceleration", kind: value, units: [rad/s^2], open_unit: true}
      - {key: levels.0.exposure, name: "exposure time", kind: value, units: [min], open_unit: true}
  - id: "5.6.4.4"
    title: Temperature
    role: environment
    key: temperature
    summary: Temperature range (the operating range of a gyro without temperature control).
    sentence: "For {levels.0.applies_to}: temperatures across {levels.0.range}."
    blanks:
      - *applies_to
      - {key: levels.0.range, name: "temperature range", kind: range, units: [degC]}
  - id: "5.6.4.5"
    title: Thermal shock
    role: environment
    key: thermal_shock
    summary: Temperature step between two limits within a stated time.
    sentence: "For {levels.0.applies_to}: a temperature step between {levels.0.range} completed within {levels.0.transition}."
    blanks:
      - *applies_to
      - {key: levels.0.range, name: "temperature limits", kind: range, units: [degC]}
      - {key: levels.0.transition, name: "transition time", kind: value, units: [s], open_unit: true}
  - id: "5.6.4.6"
    title: Thermal radiation
    role: environment
    key: thermal_radiation
    summary: Radiant flux over a wavelength band and its exposure time.
    sentence: "For {levels.0.applies_to}: thermal radiation of {levels.0.irradiance} over {levels.0.wavelength} for {levels.0.exposure}."
    blanks:
      - *applies_to
      - {key: levels.0.irradiance, name: "irradiance", kind: value, units: [W/m^2], open_unit: true}
      - {key: levels.0.wavelength, name: "wavelength band", kind: range, units: [um]}
      - {key: levels.0.exposure, name: "exposure time", kind: value, units: [min], open_unit: true}
  - id: "5.6.4.7"
    title: Ambient air pressure
    role: environment
    key: pressure
    summary: Range of ambient air pressure.
    sentence: "For {levels.0.applies_to}: ambient air pressure across {levels.0.range}."
    blanks:
      - *applies_to
      - {key: levels.0.range, name: "pressure range", kind: range, units: [Pa], open_unit: true}
  - id: "5.6.4.8"
    title: Acoustic noise
    role: environment
    key: acoustic_noise
    summary: Sound pressure level over a frequency band and its exposure time.
    sentence: "For {levels.0.applies_to}: a sound pressure level of {levels.0.level} over {levels.0.band} for {levels.0.exposure}."
    blanks:
      - *applies_to
      - {key: levels.0.level, name: "sound pressure level re 20 uPa", kind: value, units: [dB]}
      - {key: levels.0.band, name: "frequency band", kind: range, units: [Hz]}
      - {key: levels.0.exposure, name: "exposure time", kind: value, units: [s], open_unit: true}
  - id: "5.6.4.9"
    title: Humidity
    role: environment
    key: humidity
    summary: Relative humidity at a temperature for a duration.
    sentence: "For {levels.0.applies_to}: {levels.0.relative_humidity} relative humidity at {levels.0.temperature} for {levels.0.duration}."
    blanks:
      - *applies_to
      - {key: levels.0.relative_humidity, name: "relative humidity", kind: value, units: ["%"]}
      - {key: levels.0.temperature, name: "temperature", kind: value, units: [degC]}
      - {key: levels.0.duration, name: "duration", kind: value, units: [h]}
  - id: "5.6.4.10"
    title: Air currents
    role: environment
    key: air_currents
    summary: Air flow speed, with axes and direction.
    sentence: "For {levels.0.applies_to}: air currents of {levels.0.speed}."
    blanks:
      - *applies_to
      - {key: levels.0.speed, name: "air speed", kind: value, units: [m/s], open_unit: true}
  - id: "5.6.4.11"
    title: Fungus
    role: environment
    key: fungus
    summary: Fungus types, exposure length, temperature and humidity.
    sentence: "For {levels.0.applies_to}: exposure to fungus."
    blanks:
      - *applies_to
  - id: "5.6.4.12"
    title: Salt spray
    role: environment
    key: salt_spray
    summary: Salt solution concentration and exposure time.
    sentence: "For {levels.0.applies_to}: salt spray of {levels.0.concentration} concentration for {levels.0.exposure}."
    blanks:
      - *applies_to
      - {key: levels.0.concentration, name: "salt concentration", kind: value, units: ["%"]}
      - {key: levels.0.exposure, name: "exposure time", kind: value, units: [h], open_unit: true}
  - id: "5.6.4.13"
    title: Nuclear radiation
    role: environment
    key: nuclear_radiation
    summary: Total dose, dose rate, and particle fluence and energy.
    sentence: "For {levels.0.applies_to}: a total dose of {levels.0.dose} at {levels.0.dose_rate}, and {levels.0.particles} particles of at least {levels.0.energy} to a fluence of {levels.0.fluence}."
    blanks:
      - *applies_to
      - {key: levels.0.dose, name: "total dose", kind: value, units: [J/kg, rd(Si)]}
      - {key: levels.0.dose_rate, name: "dose rate", kind: value, units: ["(J/kg)/s", "rd(Si)/s"]}
      - {key: levels.0.particles, name: "particle type", kind: text}
      - {key: levels.0.fluence, name: "particle fluence", kind: value, units: [1/cm^2]}
      - {key: levels.0.energy, name: "minimum particle energy", kind: value, units: [MeV]}
  - id: "5.6.4.14"
    title: Magnetic fields
    role: environment
    key: magnetic_fields
    summary: Magnetic flux density and exposure time, with axes and direction.
    sentence: "For {levels.0.applies_to}: a magnetic flux density of {levels.0.field} for {levels.0.exposure}."
    blanks:
      - *applies_to
      - {key: levels.0.field, name: "flux density", kind: value, units: [mT], open_unit: true}
      - {key: levels.0.exposure, name: "exposure time", kind: value, units: [s], open_unit: true}
  - id: "5.6.4.15"
    title: Electromagnetic fields
    role: environment
    key: electromagnetic_fields
    summary: The standard the gyro's electromagnetic field tolerance conforms to.
    sentence: "For {levels.0.applies_to}: electromagnetic fields to {levels.0.standard}."
    blanks:
      - *applies_to
      - {key: levels.0.standard, name: "electromagnetic field standard", kind: text}
  - id: "5.6.4.16"
    title: Sand and dust
    role: environment
    key: sand_and_dust
    summary: Particle concentration, air velocity and exposure time.
    sentence: "For {levels.0.applies_to}: sand and dust of {levels.0.concentration} carried at {levels.0.velocity} for {levels.0.exposure}."
    blanks:
      - *applies_to
      - {key: levels.0.concentration, name: "particle concentration", kind: value, units: [kg/m^3], open_unit: true}
      - {key: levels.0.velocity, name: "air velocity", kind: tolerance, units: [m/s], open_unit: true, tolerance_units: [m/s], open_tolerance_unit: true}
      - {key: levels.0.exposure, name: "exposure time", kind: value, units: [s], open_unit: true}
  - id: "5.6.4.17"
    title: Solar radiation
    role: environment
    key: solar_radiation
    summary: Irradiance over a wavelength band and its exposure time.
    sentence: "For {levels.0.applies_to}: solar radiation of {levels.0.irradiance} over {levels.0.wavelength} for {levels.0.exposure}."
    blanks:
      - *applies_to
      - {key: levels.0.irradiance, name: "irradiance", kind: tolerance, units: [W/m^2], open_unit: true, tolerance_units: [W/m^2], open_tolerance_unit: true}
      - {key: levels.0.wavelength, name: "wavelength band", kind: range, units: [nm]}
      - {key: levels.0.exposure, name: "exposure time", kind: value, units: [min], open_unit: true}
  - id: "5.6.4.18"
    title: Rain
    role: environment
    key: rain
    summary: Rain rate, smallest droplet size and exposure time.
    sentence: "For {levels.0.applies_to}: rain of {levels.0.rate} with droplets of at least {levels.0.droplet_diameter} for {levels.0.exposure}."
    blanks:
      - *applies_to
      - {key: levels.0.rate, name: "rain rate", kind: tolerance, units: [mm/h], open_unit: true, tolerance_units: [mm/h], open_tolerance_unit: true}
      - {key: levels.0.droplet_diameter, name: "minimum droplet diameter", kind: value, units: [mm]}
      - {key: levels.0.exposure, name: "exposure time", kind: value, units: [s], open_unit: true}

  - {id: "5.7", title: "Life", role: requirement, path: requirements.life, summary: "Storage, dormant and operating life."}
  - id: "5.7.1"
    title: Non-operating
    role: requirement
    key: non_operating
    summary: Storage life and dormant life.
    sentence: "The gyro shall have a storage life of at least {storage} and a dormant life of at least {dormant}."
    blanks:
      - {key: storage, name: "storage life", kind: value, units: [years], open_unit: true}
      - {key: dormant, name: "dormant life", kind: value, units: [years], open_unit: true}
  - id: "5.7.2"
    title: Operating
    role: requirement
    key: operating
    summary: Operating life and the least number of start cycles.
    sentence: "The gyro shall have an operating life of at least {duration} and withstand at least {start_cycles} start cycles."
    blanks:
      - {key: duration, name: "operating life", kind: value, units: [h], open_unit: true}
      - {key: start_cycles, name: "minimum start cycles", kind: value}
  - {id: "5.8", title: "Reliability", role: requirement, path: requirements.reliability, summary: "Reliability program and MTBF."}
  - {id: "5.8.1", title: "Reliability program", role: requirement, key: program, summary: "The standard the reliability program conforms to.", sentence: "The reliability program shall conform to {standard}.", blanks: [{key: standard, name: "reliability program standard", kind: text}]}
  - {id: "5.8.2", title: "Mean time between failure (MTBF)", role: requirement, key: mtbf, summary: "Least mean time between failures.", sentence: "The mean time between failures shall be at least {minimum}.", blanks: [{key: minimum, name: "MTBF", kind: value, units: [h]}]}

  - {id: "6", title: "Quality assurance provisions", role: heading, path: quality, summary: "How conformance is verified."}
  - {id: "6.1", title: "Classification of tests", role: quality-assurance, key: classification, summary: "The test classes: acceptance, qualification, reliability."}
  - {id: "6.2", title: "Acceptance tests", role: heading, key: acceptance}
  - {id: "6.2.1", title: "Individual tests", role: quality-assurance, key: individual, summary: "Tests of 6.6 run on every gyro, their sequence and any burn-in before them.", sentence: "Every gyro shall pass the following tests of 6.6, in this order:"}
  - {id: "6.2.2", title: "Sampling plans and tests", role: heading, key: sampling}
  - {id: "6.2.2.1", title: "Sampling plans", role: quality-assurance, key: plans, summary: "The sampling plan, if one is used."}
  - {id: "6.2.2.2", title: "Sample tests", role: quality-assurance, key: sample_tests, summary: "Tests of 6.6 run on the sampled gyros in addition to the individual tests."}
  - {id: "6.2.2.3", title: "Rejection and retest", role: quality-assurance, key: rejection, summary: "What happens when a sampled gyro fails.", sentence: "When a gyro taken from a production run fails, the procuring organization shall be told at once and may refuse further items until the extent and cause of the failure are known; once the cause is corrected, every test it calls for shall be run again."}
  - {id: "6.2.2.4", title: "Defects in items already accepted", role: quality-assurance, key: defects, summary: "The manufacturer's duty to advise on defects in delivered gyros.", sentence: "When a failure investigation shows that gyros already accepted may share the defect, the manufacturer shall tell the procuring organization which items may be affected."}
  - {id: "6.3", title: "Qualification tests", role: heading, key: qualification}
  - {id: "6.3.1", title: "Qualification test samples", role: quality-assurance, key: samples, summary: "Number of gyros submitted for qualification and how they are identified.", sentence: "{count} gyros shall be submitted for qualification, each identified as a qualification sample.", blanks: [{key: count, name: "number of sample gyros", kind: value}]}
  - {id: "6.3.2", title: "Qualification tests", role: quality-assurance, key: tests, summary: "Tests of 6.6 (or combinations) run for qualification."}
  - {id: "6.4", title: "Reliability tests", role: heading, key: reliability}
  - {id: "6.4.1", title: "Burn-in", role: quality-assurance, key: burn_in, summary: "Burn-in duration and its environmental and operating conditions.", sentence: "Each gyro shall be burned in for {duration} before its acceptance tests.", blanks: [{key: duration, name: "burn-in period", kind: value, units: [h]}]}
  - id: "6.4.2"
    title: Demonstration testing
    role: quality-assurance
    key: demonstration
    summary: Number of units and test hours that demonstrate the MTBF of 5.8.2.
    sentence: "The MTBF of 5.8.2 shall be demonstrated on {units} units, each run for at least {hours_each}, for at least {total_hours} in all."
    blanks:
      - {key: units, name: "number of units", kind: value}
      - {key: hours_each, name: "minimum hours per unit", kind: value, units: [h]}
      - {key: total_hours, name: "minimum combined hours", kind: value, units: [h]}
  - {id: "6.5", title: "Test conditions and equipment", role: quality-assurance, key: conditions, summary: "The clause-11 test conditions and equipment that apply to all tests unless stated otherwise."}

  - {id: "6.6", title: "Test methods", role: heading, path: tests, summary: "The test methods of the specification; each verifies a clause-5 requirement."}
  - {id: "6.6.1", title: "Examination of product (mechanical)", role: test-method, key: examination_mechanical, procedure: "12.1"}
  - {id: "6.6.2", title: "Examination of product (electrical)", role: test-method, key: examination_electrical, procedure: "12.2"}
  - {id: "6.6.2.1", title: "Insulation resistances", role: test-method, key: insulation_resistance, procedure: "12.2.1"}
  - {id: "6.6.2.2", title: "Impedances", role: test-method, key: impedances, procedure: "12.2.2"}
  - {id: "6.6.2.3", title: "Dielectric strength", role: test-method, key: dielectric_strength, procedure: "12.2.3"}
  - {id: "6.6.3", title: "Leak test", role: test-method, key: leak, procedure: "12.3"}
  - {id: "6.6.4", title: "Input power", role: test-method, key: input_power, procedure: "12.4"}
  - {id: "6.6.5", title: "Turn-on time", role: test-method, key: turn_on_time, procedure: "12.5"}
  - {id: "6.6.6", title: "Warm-up time", role: test-method, key: warm_up_time, procedure: "12.6"}
  - {id: "6.6.7", title: "Polarity", role: test-method, key: polarity, procedure: "12.7"}
  - {id: "6.6.8", title: "Operating temperature test series", role: test-method, key: operating_temperature_series, procedure: "12.8"}
  - {id: "6.6.8.1", title: "Temperature sensor characteristics", role: test-method, key: temperature_sensor, procedure: "12.8.1"}
  - {id: "6.6.8.2", title: "Operating temperature", role: test-method, key: operating_temperature, procedure: "12.8.2"}
  - {id: "6.6.9", title: "Gyro scale factor test series", role: test-method, key: scale_factor_series, procedure: "12.9"}
  - {id: "6.6.9.1", title: "Gyro scale factor", role: test-method, key: scale_factor, procedure: "12.9.4.1"}
  - {id: "6.6.9.2", title: "Gyro scale factor errors", role: test-method, key: errors, procedure: "12.9.4.2"}
  - {id: "6.6.9.2.1", title: "Asymmetry", role: test-method, key: asymmetry, procedure: "12.9.4.2.2"}
  - {id: "6.6.9.2.2", title: "Linearity", role: test-method, key: linearity, procedure: "12.9.4.2.1"}
  - {id: "6.6.9.2.3", title: "Repeatability", role: test-method, key: repeatability, procedure: "12.9.4.2.3"}
  - {id: "6.6.9.2.4", title: "Stability", role: test-method, key: stability, procedure: "12.9.4.2.4"}
  - {id: "6.6.9.2.5", title: "Hysteresis", role: test-method, key: hysteresis, procedure: "12.9.4.2.5"}
  - {id: "6.6.9.3", title: "Gyro scale factor sensitivities", role: test-method, key: sensitivities, procedure: "12.9.4.3"}
  - {id: "6.6.9.3.1", title: "Temperature", role: test-method, key: temperature, procedure: "12.9.4.3.1"}
  - {id: "6.6.9.3.2", title: "Acceleration", role: test-method, key: acceleration, procedure: "12.9.4.3.2"}
  - {id: "6.6.9.3.3", title: "Other sensitivities", role: test-method, key: other, procedure: "12.9.4.3.3"}
  - {id: "6.6.10", title: "Input rate limits test", role: test-method, key: input_rate_limits, procedure: "12.10"}
  - {id: "6.6.11", title: "Drift rate test series", role: test-method, key: drift_rate_series, procedure: "12.11"}
  - {id: "6.6.11.1", title: "Bias", role: test-method, key: bias, procedure: "12.11.4.1.1"}
  - {id: "6.6.11.1.1", title: "Repeatability", role: test-method, key: repeatability, procedure: "12.11.4.2"}
  - {id: "6.6.11.1.2", title: "Sensitivities", role: test-method, key: sensitivities, procedure: "12.11.4.3"}
  - {id: "6.6.11.2", title: "Measurement noise", role: test-method, key: measurement_noise, procedure: "12.11.4.1"}
  - {id: "6.6.11.3", title: "Random drift", role: test-method, key: random_drift, procedure: "12.11.4.1.2"}
  - {id: "6.6.11.3.1", title: "Angle random walk", role: test-method, key: angle_random_walk, procedure: "12.11.4.1.2"}
  - {id: "6.6.11.3.2", title: "Bias instability", role: test-method, key: bias_instability, procedure: "12.11.4.1.2"}
  - {id: "6.6.11.3.3", title: "Rate random walk", role: test-method, key: rate_random_walk, procedure: "12.11.4.1.2"}
  - {id: "6.6.11.3.4", title: "Ramp", role: test-method, key: ramp, procedure: "12.11.4.1.2"}
  - {id: "6.6.12", title: "Input axis alignment test series", role: test-method, key: alignment_series, procedure: "12.12"}
  - {id: "6.6.12.1", title: "Misalignment (nominal)", role: test-method, key: misalignment, procedure: "12.12.4.1"}
  - {id: "6.6.12.2", title: "Alignment repeatability", role: test-method, key: repeatability, procedure: "12.12.4.2"}
  - {id: "6.6.12.3", title: "Alignment sensitivities", role: test-method, key: sensitivities, procedure: "12.12"}
  - {id: "6.6.13", title: "Angle storage", role: test-method, key: angle_storage, procedure: "12.13"}
  - {id: "6.6.13.1", title: "Normal operation angle storage", role: test-method, key: normal_operation, procedure: "12.13.1"}
  - {id: "6.6.13.2", title: "Over-range operation angle storage", role: test-method, key: over_range, procedure: "12.13.2"}
  - {id: "6.6.13.3", title: "Across power interrupt operation angle storage", role: test-method, key: power_interrupt, procedure: "12.13.3"}
  - {id: "6.6.14", title: "Run down time", role: test-method, key: run_down_time, procedure: "12.14"}
  - {id: "6.6.15", title: "Transfer function", role: test-method, key: transfer_function, procedure: "12.15"}
  - {id: "6.6.16", title: "Generated fields", role: test-method, key: generated_fields, procedure: "12.16"}
  - {id: "6.6.16.1", title: "Electromagnetic interference", role: test-method, key: electromagnetic_interference, procedure: "12.16.1"}
  - {id: "6.6.16.2", title: "Acoustic noise", role: test-method, key: acoustic_noise, procedure: "12.16.2"}
  - {id: "6.6.17", title: "Environmental test series", role: test-method, key: environment, procedure: "12.17"}
  - {id: "6.6.17.1", title: "Temperature", role: test-method, key: temperature, procedure: "12.17"}
  - {id: "6.6.17.2", title: "Mechanical shock", role: test-method, key: mechanical_shock, procedure: "12.17"}
  - {id: "6.6.17.3", title: "Thermal shock", role: test-method, key: thermal_shock, procedure: "12.17"}
  - {id: "6.6.17.4", title: "Vibration", role: test-method, key: vibration, procedure: "12.17"}
  - {id: "6.6.17.4.1", title: "Linear", role: test-method, key: linear, procedure: "12.17"}
  - {id: "6.6.17.4.2", title: "Angular", role: test-method, key: angular, procedure: "12.17"}
  - {id: "6.6.17.5", title: "Acceleration", role: test-method, key: acceleration, procedure: "12.17"}
  - {id: "6.6.17.5.1", title: "Linear", role: test-method, key: linear, procedure: "12.17"}
  - {id: "6.6.17.5.2", title: "Angular", role: test-method, key: angular, procedure: "12.17"}
  - {id: "6.6.17.6", title: "Fungus", role: test-method, key: fungus, procedure: "12.17"}
  - {id: "6.6.17.7", title: "Humidity", role: test-method, key: humidity, procedure: "12.17"}
  - {id: "6.6.17.8", title: "Salt spray", role: test-method, key: salt_spray, procedure: "12.17"}
  - {id: "6.6.17.9", title: "Acoustic noise", role: test-method, key: acoustic_noise, procedure: "12.17"}
  - {id: "6.6.17.10", title: "Thermal radiation", role: test-method, key: thermal_radiation, procedure: "12.17"}
  - {id: "6.6.17.11", title: "Air currents", role: test-method, key: air_currents, procedure: "12.17"}
  - {id: "6.6.17.12", title: "Nuclear radiation", role: test-method, key: nuclear_radiation, procedure: "12.17"}
  - {id: "6.6.17.13", title: "Pressure", role: test-method, key: pressure, procedure: "12.17"}
  - {id: "6.6.17.14", title: "Magnetic fields", role: test-method, key: magnetic_fields, procedure: "12.17"}
  - {id: "6.6.17.15", title: "Electromagnetic fields", role: test-method, key: electromagnetic_fields, procedure: "12.17"}
  - {id: "6.6.17.16", title: "Sand and dust", role: test-method, key: sand_and_dust, procedure: "12.17"}
  - {id: "6.6.17.17", title: "Solar radiation", role: test-method, key: solar_radiation, procedure: "12.17"}
  - {id: "6.6.17.18", title: "Rain", role: test-method, key: rain, procedure: "12.17"}
  - {id: "6.6.17.19", title: "Other", role: test-method, key: other, procedure: "12.17"}
  - {id: "6.6.18", title: "Life test", role: test-method, key: life, procedure: "12.18"}
  - {id: "6.6.18.1", title: "Non-operating", role: test-method, key: non_operating, procedure: "12.18.1"}
  - {id: "6.6.18.2", title: "Operating", role: test-method, key: operating, procedure: "12.18.2"}
  - {id: "6.6.19", title: "Reliability test", role: test-method, key: reliability, procedure: "12.19"}

  - id: "7"
    title: Preparation for delivery
    role: delivery
    path: delivery
    summary: How the gyro is preserved, packaged, packed and its shipping containers marked.
    sentence: "Preservation and packaging: {preservation_and_packaging} Packing: {packing} Marking of shipping containers: {marking}"
    blanks:
      - {key: preservation_and_packaging, name: "preservation and packaging", kind: text}
      - {key: packing, name: "packing", kind: text}
      - {key: marking, name: "marking of shipping containers", kind: text}
  - {id: "8", title: "Notes", role: heading, path: notes, summary: "Information for the procuring organization."}
  - {id: "8.1", title: "Intended use", role: note, key: intended_use, summary: "The application, where describing it helps.", sentence: "Intended use: {description}", blanks: [{key: description, name: "intended use", kind: text}]}
  - id: "8.2"
    title: Ordering data
    role: note
    key: ordering_data
    summary: What the procuring documents state when the gyro is ordered.
    sentence: "The procuring documents shall state: this specification ({specification}); the level of packaging and packing ({packaging_level}); the mode of shipment ({shipment}); whether sampling plan tests are run ({sampling_tests}); the number of preproduction samples for qualification ({preproduction_samples}); and the data package ({data_package})."
    blanks:
      - {key: specification, name: "title, number and date of this specification", kind: text}
      - {key: packaging_level, name: "level of packaging and packing", kind: text}
      - {key: shipment, name: "mode of shipment", kind: text}
      - {key: sampling_tests, name: "whether sampling plan tests are conducted", kind: choice, choices: ["yes", "no"]}
      - {key: preproduction_samples, name: "number of preproduction samples for qualification", kind: value}
      - {key: data_package, name: "data package", kind: text}
  - id: "8.3"
    title: Model equation
    role: note
    key: model_equation
    summary: The form of the 8.3 model equation that matches the output type and operating mode.
    sentence: "The model equation is stated in its {form} form."
    blanks:
      - {key: form, name: "model equation form", kind: choice, choices: [analog, digital, frequency, ratiometric, whole-angle]}
