# Clauses 11 and 12 of IEEE Std 1431-2004 as procedures a technician can run, in this project's own
# words: the clause numbers, titles, units and symbols are the standard's; every sentence is ours.
#
# Each entry is keyed by the id of the clause it is printed in. Its texts name the blanks they show:
# `{key}` is a blank of that clause by its key (`setup.voltage`; a list blank by its `0` key,
# `setup.temperatures.0`, prints every item), `{id:key}` a blank of another clause
# (`{11.1.2.1:rate_limit}`, `{X.11.latitude:project.latitude}`), and `[ … ]` is left out when none
# of the blanks inside it is filled. The catalog refuses a name that is not a blank of its clause,
# and a setup or results entry that leaves a blank of its clause unnamed (the entry replaces the
# clause's list of values, so every value must appear in it). The clause references that say which
# requirement a result is judged against are not named here: the renderer prints each as the
# acceptance sentence of its results clause.
#
# Fields: `text` (paragraphs), `equipment` (the test equipment of a 12.x.2 clause, after the shared
# lead-in), `setup` (how the gyro is mounted and conditioned; `conditions: true` adds the shared
# standard-conditions item), `steps` (numbered; a step may carry `table:` a list key whose items
# print as a table, with `record:` columns left empty for the readings), `record` (what the
# technician writes down), `compute` (numbered reduction steps) and `equation` (least-squares,
# allan-variance or misalignment).

conditions: "Keep to the standard test conditions of 11.1[: ambient temperature {11.1.1.1.2:value}][, ambient pressure {11.1.1.1.1:value}][, relative humidity {11.1.1.1.3:range}][, magnetic field at most {11.1.1.2:limit}][; the gyro counts as at thermal equilibrium once its temperature changes by no more than {11.1.2.1:rate_limit}][; the mounting keeps the IRA aligned to the fixture within {11.1.2.2:alignment}]."
equipment_lead: "Besides the standard operating equipment of 11.2.2, this test uses the following, taken from the test equipment of 11.2.3:"

procedures:
  # Clause 11: the conditions every procedure starts from.
  "11.1.1.2":
    text: ["Keep the magnetic field at the gyro to {limit} or less; where its direction matters, state it in the test record."]
  "11.1.1.4.1":
    text: ["Use a mounting base whose tilt from the local vertical stays within {limit} for the whole test."]
  "11.1.1.4.2":
    text: ["The site's linear vibration stays at or below {limit} rms along each of three orthogonal axes over {band}."]
  "11.1.1.4.3":
    text: ["The site's angular vibration stays at or below {limit} rms about each of three orthogonal axes over {band}."]
  "11.1.2.1":
    text: ["Start a test that needs a stable temperature only once the gyro's temperature changes by no more than {rate_limit}; note in the record how that temperature was measured."]
  "11.1.2.2":
    text: ["Mount the gyro so that its IRA stays aligned to the test fixture within {alignment} under every condition of the test."]
  "11.1.3.3":
    text: ["Wire the gyro and the test equipment as drawn in {schematic}, with the phasing shown there."]
  "11.1.4":
    steps: ["Bring the gyro to operation with this sequence: {sequence}"]
  "11.1.5":
    steps: ["Turn the gyro off with this sequence: {sequence}"]
  "11.2.1":
    text:
      - "Choose test equipment whose accuracy and response are fine enough for the requirement each test judges[; the rate table's rate is known to {X.11.table_rate_accuracy:project.table_rate_accuracy}][ and the mounting fixture is aligned to the table axis within {X.11.fixture_alignment:project.fixture_alignment}]."
      - "Let the test equipment warm up and settle before a run, and set its limits so that no electrical, mechanical or thermal input can exceed what the gyro is rated for."
      - "Design the mounting fixture after the installation of the application; where the gyro is temperature controlled, record its operating temperature, how that temperature is determined and when it counts as settled."
  "11.2.2":
    text: ["Operate the gyro in every test with: {list}"]
  "11.2.3":
    text: ["Stimulate and measure the gyro with: {list}"]
  "11.2.4":
    text: ["Control the test equipment with: {list}"]

  # 12.1
  "12.1":
    setup: ["Place the gyro under good light on a clean bench, with the drawings of its outline and markings at hand."]
    steps:
      - "Inspect the exterior by eye for cracks, chips, loose parts, foreign matter and poor finish."
      - "Check the identification and the axis markings against the drawings."
      - "Measure the outline and mounting dimensions and weigh the gyro."
    record: ["Each dimension and the weight measured, and every defect found, with where it is."]

  # 12.2 Examination of product - electrical
  "12.2":
    text: ["Where the case holds preamplifiers or other sensitive parts, choose test voltages that cannot damage them."]
  "12.2.1.1":
    text: ["Measures the resistance of the insulation between isolated circuits and between each of them and the case."]
  "12.2.1.2":
    equipment: ["Megohmmeter able to apply the dc voltage of 12.2.1.3"]
  "12.2.1.3":
    setup: ["Gyro unpowered, its connector pins accessible; list the pairs of isolated circuits and the circuits isolated from the case."]
    steps:
      - "Apply {setup.voltage} dc between one pair of isolated circuits, and hold it for {setup.duration}."
      - "Read the resistance at the end of that time and remove the voltage."
      - "Repeat for every pair of isolated circuits and between each isolated circuit and the case."
    record: ["For each pair: the circuits, the voltage applied and the resistance read."]
  "12.2.1.4":
    compute: ["Take the lowest resistance read as the result."]
  "12.2.2.1":
    text: ["Measures the impedance of each gyro circuit the specification lists."]
  "12.2.2.2":
    equipment:
      - "Impedance bridge with a signal generator set to the frequency of each impedance"
      - "DC resistance bridge or other resistance meter"
  "12.2.2.3":
    setup: ["Let the gyro reach thermal equilibrium at the temperature of {setup.temperature_clause}, so that temperature does not drift the readings."]
    steps:
      - "Connect the bridge to the first circuit listed in {setup.impedances_clause}, with the smallest test current the instruments can resolve."
      - "Keep the test current flowing without a break for {setup.duration} and read the impedance."
      - "Repeat for every circuit of the list."
    record: ["For each circuit: the frequency, the test current and the impedance read."]
  "12.2.2.4":
    compute: ["Compare each impedance read with its stated value."]
  "12.2.3.1":
    text: ["Checks that the insulation holds at the rated voltage with margin for switching transients, between isolated circuits and between the case and each circuit isolated from it."]
  "12.2.3.2":
    equipment: ["AC high-voltage source with voltmeter and leakage-current meter"]
  "12.2.3.3":
    setup: ["Gyro unpowered; the high-voltage leads between the insulated portion and the case ground."]
    steps:
      - "Raise the voltage from zero, as evenly as possible, at about {setup.ramp_rate} until it reaches {setup.voltage} rms at {setup.frequency}."
      - "Hold the voltage for {setup.duration} while reading the leakage current."
      - "Lower the voltage slowly to zero, so that no surge reaches the gyro."
      - "Repeat for every insulated portion."
    record: ["For each portion: the voltage, the hold time and the highest leakage current read."]
  "12.2.3.4":
    compute: ["Take the highest leakage current read, and note any breakdown or flash-over."]
  "12.2.4.1":
    text: ["Checks that electrostatic discharges neither upset the gyro while it runs nor damage it."]
  "12.2.4.2":
    equipment: ["ESD simulator and discharge network of the chosen test standard (IEEE Std C62.38 or IEC 61000-4-2)"]
  "12.2.4.3":
    setup: ["Gyro operating and its output recorded, on the grounded bench the chosen ESD standard describes."]
    steps:
      - "Choose the discharge method (contact or air), the body model, the voltage and the test points from the chosen ESD standard and the specification."
      - "Apply the discharges to each test point while the gyro operates, and watch its output."
      - "After the last discharge, check that the gyro still operates normally."
    record: ["The method, model, voltage and points used, and any upset or failure seen."]
  "12.2.4.4":
    compute: ["Judge whether the gyro operated properly during and after the discharges."]

  # 12.3
  "12.3.1":
    text: ["Checks the seal of the gyro case."]
  "12.3.2":
    equipment:
      - "Helium leak detector"
      - "Vacuum enclosure"
  "12.3.3":
    setup: ["Clean dirt and grease off the gyro case. The steps below suit a gas-filled gyro with a helium trace; a vacuum-sealed gyro may show its seal through a parameter such as the run-down time instead."]
    steps:
      - "Place the gyro in the vacuum enclosure and pump it to {setup.pressure}."
      - "Let the gyro settle at {setup.temperature}."
      - "Measure the helium leak rate with the leak detector."
    record: ["The enclosure pressure, the gyro temperature and the leak rate."]
  "12.3.4":
    compute: ["Take the leak rate measured as the result."]

  # 12.4
  "12.4.1":
    text: ["Measures the power (or current) the gyro draws from each supply."]
  "12.4.2":
    equipment: ["Power (or current) meter on each supply line"]
  "12.4.3":
    setup:
      - "Put a power (or current) meter in each supply line of the gyro."
    conditions: true
    steps:
      - "Apply power as stated in {setup.power_clause}."
      - "Read the power (or current) drawn from each supply once the gyro operates steadily."
    record: ["For each supply: the voltage and the power (or current) drawn."]
  "12.4.4":
    compute: ["Add the power drawn from every supply."]

  # 12.5
  "12.5.1":
    text: ["Measures the time from power-on until the gyro output is usable."]
  "12.5.2":
    equipment:
      - "Rate table with angle or rate readout to suit the gyro's output[, rate accurate to {X.11.table_rate_accuracy:project.table_rate_accuracy}]"
      - "Equipment that measures and records the gyro output"
      - "Timer"
  "12.5.3":
    setup:
      - "Mount the gyro in the fixture on the rate table with the IRA parallel to the table axis within {setup.alignment}, and connect it to the output measuring equipment."
    conditions: true
    steps:
      - "Start the table and set it turning at {setup.table_rate}."
      - "Apply power to the gyro and start the timer at the same instant."
      - "Record the gyro output against the elapsed time until it has settled."
    record: ["The gyro output against the time since power was applied."]
  "12.5.4":
    compute:
      - "Correct the recorded rate for the earth rate along the IRA[ (site latitude {X.11.latitude:project.latitude})] and for the bias."
      - "Find the time from power-on until the indicated rate stays within {results.rate_tolerance} of the table rate; that time is the turn-on time."

  # 12.6
  "12.6.1":
    text: ["Finds how long after power-on the gyro, started from stated conditions, takes to reach its 5.3 performance."]
  "12.6.2":
    equipment:
      - "Rate table"
      - "Equipment that measures and records the gyro output"
      - "Timer"
  "12.6.3":
    setup:
      - "The start departs from the standard conditions below as follows: {setup.starting_conditions}"
    conditions: true
    steps:
      - "Energize the gyro with this starting sequence: {setup.starting_sequence}"
      - "Record the performance characteristics the warm-up requirement names, against the time since power-on, for {setup.duration}."
    record: ["Each characteristic against the time since power-on."]
  "12.6.4":
    compute: ["Find the time after which every recorded characteristic stays within its stated performance; that time is the warm-up time."]

  # 12.7
  "12.7.1":
    text: ["The test shows the sign of the output with respect to the IRA defined in {ira_clause}."]
  "12.7.2":
    equipment:
      - "Rate table"
      - "Equipment that reads the gyro output"
  "12.7.3":
    setup:
      - "Mount the gyro on the rate table with the IRA nominally parallel to the table axis, and connect it to the output measuring equipment."
    conditions: true
    steps:
      - "Turn the table up to {setup.table_rate} with its rate vector pointing along the positive IRA, and note the sign of the output."
      - "Turn the table at the same rate the other way, and note the sign of the output again."
    record: ["The direction of each table rotation and the sign of the gyro output in it."]
  "12.7.4":
    compute: ["Compare the two signs with the positive direction of the IRA."]

  # 12.8
  "12.8.1":
    text: ["This test is run only where the gyro brings its temperature sensor out on terminals."]
  "12.8.1.1":
    text: ["Measures the temperature sensor output and how it changes with temperature."]
  "12.8.1.2":
    equipment:
      - "Temperature-controlled chamber"
      - "Equipment that measures the temperature sensor output"
  "12.8.1.3":
    setup:
      - "Mount the gyro, unpowered, in the temperature-controlled chamber."
    conditions: true
    steps:
      - text: "For each chamber temperature of the table below, let the unpowered gyro settle for {setup.stabilization}, then read the chamber temperature and the sensor output. Where the gyro is temperature controlled, one temperature lies above its operating temperature and one below."
        table: setup.temperatures
        record: [Chamber temperature read, Sensor output]
      - "Throughout, keep the power into the sensor at or below {setup.sensor_power}."
    record: ["The chamber temperature and the sensor output at each point."]
  "12.8.1.4":
    compute:
      - "Check the sensor outputs read against the range stated for the sensor output."
      - "Fit a straight line to the sensor output against the chamber temperature; its slope is the sensor scale factor."
  "12.8.2":
    text: ["This test is run only on a temperature-controlled gyro."]
  "12.8.2.1":
    text: ["Shows, from the temperature sensor output, that the operating temperature of the gyro stays within its range."]
  "12.8.2.2":
    equipment:
      - "Temperature measuring equipment"
      - "Temperature chamber, where one is needed"
      - "Equipment that measures the temperature sensor output"
  "12.8.2.3":
    setup: []
    conditions: true
    steps:
      - "Let the operating gyro settle for {setup.stabilization}."
      - "Change the chamber temperature at {setup.chamber_rate} across the range of 5.6.4.4, reading the gyro's temperature sensor output as it changes."
    record: ["The chamber temperature and the sensor output against time."]
  "12.8.2.4":
    compute: ["Convert the sensor outputs to the gyro temperature and find its lowest and highest value."]

  # 12.9
  "12.9.1":
    text: ["Measures the scale factor, its errors and its sensitivities."]
  "12.9.2":
    equipment:
      - "Rate table with angle or rate readout to suit the gyro's output[, rate accurate to {X.11.table_rate_accuracy:project.table_rate_accuracy}]"
      - "Equipment that measures and records the gyro output"
      - "Gyro electronics and power supplies"
      - "Timer"
      - "Temperature control equipment"
  "12.9.3.1":
    setup:
      - "Level the rate table axis to within {setup.table_vertical} of the vertical."
      - "Mount the gyro in the fixture with its IRA parallel to the table axis within {setup.alignment}, connect it to the output measuring equipment and set the recorder to log the elapsed time with the gyro output."
    conditions: true
    steps:
      - "Begin with a warm-up run, long enough to show how the scale factor settles after power-on."
      - "With the table at rest, record the output at one or more table positions; this zero-rate output removes the earth rate and the uncompensated drift from the data."
      - text: "Run each row of the table below in turn: the input rate in the direction shown, over the number of revolutions shown, taking the number of measurements shown, and record the output of each measurement. The output is the indicated rate for a force-rebalance gyro and the angle increment of each sample interval for a whole-angle gyro; a whole-angle gyro may also be sampled at angles other than whole revolutions, to show errors that repeat with the revolution."
        table: setup.rates
        record: [Output data]
      - "Repeat the rates as often as the repeatability and stability requirements need."
    record: ["The elapsed time and the gyro output of every measurement, with the rate, direction and revolutions of its row, and the zero-rate outputs."]
  "12.9.3.2.1":
    steps:
      - text: "With the temperature control equipment, bring the gyro to each temperature of the table below and hold it there for at least {setup.dwell}; then run the rates of 12.9.3.1 (a subset of them will do)."
        table: setup.temperatures
        record: [Output data]
    record: ["The temperature of each run with its 12.9.3.1 data."]
  "12.9.3.2.2":
    steps:
      - text: "Tilt the table axis from the vertical to each angle of the table below, within {setup.tilt_tolerance}, and run the rates of 12.9.3.1 there."
        table: setup.tilts
        record: [Output data]
    record: ["The tilt of each run with its 12.9.3.1 data."]
  "12.9.3.2.3":
    steps: ["Repeat 12.9.3.1 under each further condition the specification states, such as changes of the supply voltage, frequency, ripple or current."]
  "12.9.4.1":
    compute:
      - "Subtract the zero-rate output of 12.9.3.1 from each output."
      - "Fit a straight line to the corrected output against the input rate by least squares; its slope is the scale factor S."
    equation: least-squares
  "12.9.4.2.1":
    compute: ["From the fit of 12.9.4.1, take the residual of each input (the output less the fitted line) and express it as the 5.3.2.1.1 limit does (of full scale or of output)."]
  "12.9.4.2.2":
    compute: ["At each rate, divide the difference of the scale factor magnitudes for positive and negative inputs by the mean of the two magnitudes."]
  "12.9.4.2.3":
    compute: ["From the repeated runs of 12.9.3.1, compute the spread of the scale factor between runs, as the statistic the requirement names."]
  "12.9.4.2.4":
    compute: ["From the measurements of 12.9.3.1 taken over the stated period of continuous operation, compute the variation of the scale factor."]
  "12.9.4.2.5":
    compute: ["Compare the scale factors measured on rising and on falling temperature, and on rising and on falling rate, in the runs of 12.9.3.1."]
  "12.9.4.3":
    text: ["Where the gyro comes with a scale factor model (temperature, acceleration or other), apply it to the data before these reductions."]
  "12.9.4.3.1":
    compute: ["Take the largest change of the scale factor over the test temperatures of 12.9.3.2.1 and divide it by the temperature range covered."]
  "12.9.4.3.2":
    compute: ["Take the largest change of the scale factor over the tilts of 12.9.3.2.2 and divide it by the range of acceleration along the IRA they cover."]
  "12.9.4.3.3":
    compute: ["Reduce the data of 12.9.3.2.3 in the same way as 12.9.4.3.1, against the condition changed."]

  # 12.10
  "12.10.1":
    text: ["Measures the input rate limits."]
  "12.10.2":
    equipment:
      - "Rate table with angle or rate readout to suit the gyro's output"
      - "Gyro mounting fixture"
      - "Equipment that measures and records the gyro output"
      - "Timer"
  "12.10.3":
    steps:
      - "Install and operate the gyro as in 12.9.3."
      - "Run the procedure of 12.9.3.1 with rates that include the input rate limits of {setup.rate_limits_clause}."
    record: ["The data of 12.9.3.1 at every rate, the limits included."]
  "12.10.4":
    compute: ["Compute the scale factor and its linearity error as 12.9.4.1 and 12.9.4.2.1 do, from a data set that keeps the largest input rate of {results.maximum_rate_clause}."]

  # 12.11
  "12.11.1":
    text: ["Measures the bias, the random drift, the measurement noise and the environmentally sensitive drift, with their repeatability and sensitivities."]
  "12.11.2":
    equipment:
      - "Precise positioning fixture"
      - "Equipment that measures and records the gyro output (with a digitizer for an analog output)"
      - "Timer"
      - "Temperature control equipment"
      - "Magnetic field generator"
      - "Spectrum analyser (for an analog output)"
  "12.11.3.1":
    setup:
      - "Mount the gyro with its {setup.axis} {setup.orientation} within {setup.alignment}, placed so that the earth rate along the input axis[ (site latitude {X.11.latitude:project.latitude})] and the ambient magnetic field can be allowed for."
    conditions: true
    steps:
      - "Connect the gyro to the output measuring equipment and energize it."
      - "Record the output for {setup.duration}, accumulating the data over sample intervals of {setup.sample_interval}."
    record: ["The output of every sample interval with its time; the record is long enough for the confidence the requirements need, and sampled at least twice as fast as the highest frequency of interest."]
  "12.11.3.2":
    steps: ["Run 12.11.3.1 again {setup.repetitions} times, with the conditions of {setup.conditions_clause} between runs."]
    record: ["The record of each run, with what was done between runs."]
  "12.11.3.3.1":
    steps:
      - "With the temperature control equipment, settle the gyro at {setup.temperature.first} and run 12.11.3.1."
      - text: "Repeat at each further temperature of the table below."
        table: setup.temperature.additional
        record: [Output record]
    record: ["The temperature of each run with its 12.11.3.1 record."]
  "12.11.3.3.2":
    setup:
      - "Mount the gyro in the temperature-controlled chamber, with the sensors of the measured and of the controlled temperature where the test record says."
    conditions: true
    steps:
      - "Hold the gyro at {setup.ramp.start} for {setup.ramp.stabilization}."
      - "Record the gyro output as in 12.11.3.1, with the output of its temperature sensor."
      - "Keep recording while the chamber ramps to {setup.ramp.end} at {setup.ramp.rate}; the profile may add settled holds between ramps, with one after the last."
    record: ["The gyro output and the sensor temperature against time over the whole profile."]
  "12.11.3.3.3":
    steps: ["Repeat 12.11.3.1 under each further condition the specification states, such as changes of the supply voltage, frequency, ripple or current."]
  "12.11.4":
    text: ["The records of 12.11.3 are reduced by least squares and by the Allan variance (IEEE Std 952 or IEEE Std 647, Annex C) or a PSD; agree the model and the reduction with the user beforehand."]
  "12.11.4.1.1":
    compute:
      - "Drop the warm-up from the record of 12.11.3.1."
      - "Multiply the mean output of each sample interval by the scale factor to get a rate, and remove the earth rate component along the input axis[ (site latitude {X.11.latitude:project.latitude})]."
      - "Average those drift rates; the average is the bias DF."
  "12.11.4.1.2":
    compute:
      - "Drop the warm-up from the record of 12.11.3.1."
      - "PSD: take the power spectral density of the output (spectrum analyser or discrete Fourier transform) and read the noise terms from it."
      - "Allan variance: from the angles θk integrated through each sample, form the Allan variance for cluster times τ = nT0, n = 1, 2, … up to below (M − 1)/2, as in the first equation below."
      - "Fit the last equation below to those estimates to get N, B, K, R and Q; add Markov or sinusoidal terms where the record shows them."
    equation: allan-variance
  "12.11.4.2":
    compute: ["Compute the bias of each run of 12.11.3.2 as 12.11.4.1.1 does, and their spread as the statistic the requirement names."]
  "12.11.4.3":
    text: ["Where the gyro comes with a bias model (temperature, acceleration or other), apply it to the data before these reductions."]
  "12.11.4.3.1":
    compute:
      - "Compute the bias of each run of 12.11.3.3.1 (warm-up dropped) as 12.11.4.1.1 does."
      - "Fit a straight line to the bias against the test temperature by least squares; its slope is the temperature sensitivity."
  "12.11.4.3.2":
    compute: ["From the record of 12.11.3.3.2 (warm-up dropped), take the largest change of the bias and divide it by the ramp rate."]
  "12.11.4.3.3":
    compute: ["Reduce the data of 12.11.3.3.3 in the same way as 12.11.4.3.1, against the condition changed."]

  # 12.12
  "12.12.1":
    text: ["Measures the misalignment of the IA to the IRA."]
  "12.12.2":
    equipment:
      - "Rate table with angle readout"
      - "Right-angle test fixture[ aligned within {X.11.fixture_alignment:project.fixture_alignment}]"
      - "Equipment that measures and records the gyro output"
  "12.12.3.1":
    setup:
      - "Mount the gyro in the fixture on the rate table with the IRA perpendicular to the table axis within {setup.alignment}. Where the direction of the misalignment matters, start with the XRA along the positive table axis."
    conditions: true
    steps:
      - "Turn the table at {setup.table_rate} positive and record the output over {setup.revolutions} revolutions."
      - "Turn the table negative, at a rate whose magnitude matches the positive one within {setup.rate_match}, and record the output over the same number of revolutions."
      - "Turn the gyro +90° about the IRA (the YRA now along the positive table axis) and repeat both rates."
      - "To cancel the fixture's own error, turn the gyro 180° about the IRA in the fixture and repeat."
    record: ["The mean output for each rate sign and each orientation, with the table rates."]
  "12.12.3.2":
    steps: ["Run 12.12.3.1 again {setup.repetitions} times, with the conditions of {setup.conditions_clause} between runs."]
    record: ["The data of each run, with what was done between runs."]
  "12.12.4.1":
    compute:
      - "For each orientation, divide the difference of the outputs at positive and negative rate by twice the scale factor of 12.9.4.1 times the table rate; this gives δ1 (first orientation) and δ2 (turned 90°)."
      - "Combine the two as below to get the misalignment α; with the XRA and YRA used as in 12.12.3.1, δ1 and δ2 are Θy and −Θx of the 8.3 model equation."
    equation: misalignment
  "12.12.4.2":
    compute: ["Compute the misalignment of each run of 12.12.3.2 as 12.12.4.1 does and compare it with the result of 12.12.4.1."]

  # 12.13
  "12.13.1":
    text: ["This test applies only to force-rebalance operation and needs the pickoff signal brought out."]
  "12.13.1.1":
    text: ["Measures the angle the gyro stores under rates and angular accelerations within the operating environment."]
  "12.13.1.2":
    equipment:
      - "Recorder for the pickoff signal"
      - "Rate table"
  "12.13.1.3":
    setup: ["Mount the gyro with its IA parallel to the table axis and connect the pickoff signal to the recorder."]
    conditions: true
    steps:
      - "Start recording the pickoff signal."
      - "Apply angular rates and accelerations up to the operating limits of {setup.environment_clause}."
    record: ["The pickoff signal with the table rate against time."]
  "12.13.1.4":
    compute: ["Take the largest excursion of the pickoff signal as the angle stored."]
  "12.13.2":
    text: ["This test applies only to force-rebalance operation and needs the pickoff signal brought out."]
  "12.13.2.1":
    text: ["Measures the angle the gyro stores under rates and angular accelerations beyond the operating limits."]
  "12.13.2.2":
    equipment:
      - "Recorder for the pickoff signal"
      - "Rate table"
  "12.13.2.3":
    setup: ["Mount the gyro with its IA parallel to the table axis and connect the pickoff signal to the recorder."]
    conditions: true
    steps:
      - "Start recording the pickoff signal."
      - "Apply angular rates and accelerations beyond the operating limits of {setup.environment_clause}, far enough that the rebalance loop saturates."
    record: ["The pickoff signal with the table rate against time."]
  "12.13.2.4":
    compute: ["Take the largest excursion of the pickoff signal as the angle stored."]
  "12.13.3":
    text: ["This test applies to force-rebalance and whole-angle operation."]
  "12.13.3.1":
    text: ["Measures the angle the gyro stores across an interruption of its power."]
  "12.13.3.2":
    equipment:
      - "Recorder for the gyro output"
      - "Rate table with angle readout"
  "12.13.3.3":
    setup: ["Mount the gyro with its IA parallel to the table axis and connect its output to the recorder."]
    conditions: true
    steps:
      - "Start recording the gyro output and the table angle."
      - "Apply angular rates and accelerations within the operating limits of {setup.environment_clause}."
      - "Interrupt the gyro's power for the time of {setup.interrupt_clause}, then restore it while the motion goes on."
    record: ["The gyro output and the table angle against time, with the moment and length of the interrupt."]
  "12.13.3.4":
    compute:
      - "Whole-angle operation: compare the output after the interrupt with the table angle."
      - "Force-rebalance operation: compare the integrated output after the interrupt with the table angle."

  # 12.14
  "12.14":
    text: ["This test needs the inputs of the loop that maintains the vibration amplitude brought out."]
  "12.14.1":
    text: ["Measures how long the resonator takes to stop vibrating."]
  "12.14.2":
    equipment: ["Recorder for the input of the amplitude control loop"]
  "12.14.3":
    setup: ["Connect the recorder to the amplitude control loop input that measures the vibration amplitude."]
    conditions: true
    steps:
      - "Start recording that signal with the gyro operating."
      - "Switch off the amplitude control loop and the gyro's other functions, and keep recording until the amplitude has died away."
    record: ["The vibration amplitude against the time since switch-off."]
  "12.14.4":
    compute: ["Find the time from switch-off until the amplitude falls to zero[ or to {X.5.3.8.threshold:project.run_down_threshold} of its operating value]."]

  # 12.15
  "12.15.1":
    text: ["Measures the transfer function of the gyro: the amplitude and the phase lag of its response against the frequency of the input rate."]
  "12.15.2":
    equipment:
      - "Rate table able to oscillate, with angle or rate readout to suit the gyro's output"
      - "Gyro mounting fixture"
      - "Equipment that measures and records both the gyro and the table output (a dynamic signal analyser for analog outputs, transfer function software for digital ones)"
  "12.15.3":
    setup: ["Mount the gyro on the rate table with its positive IRA along the table axis vector, the two aligned within {setup.alignment}."]
    conditions: true
    steps:
      - text: "Oscillate the table at a series of frequencies[ over {X.12.15.frequencies:project.transfer_function_frequencies}, such as the points of the table below (a 1-2-5 series with both ends)], and at each frequency record the gyro output and the table output together."
        table: "X.12.15.frequencies:project.transfer_function_frequencies"
        record: [Amplitude ratio, Phase lag]
      - "Find the amplitude ratio and the phase of the gyro output relative to the table output; take care where the two outputs differ in kind (angle or rate, analog or digital)."
    record: ["For each frequency: the amplitude ratio and the phase lag."]
  "12.15.4":
    compute: ["Plot the amplitude ratio and the phase lag against frequency."]

  # 12.16
  "12.16.1.1":
    text: ["{purpose}"]
  "12.16.1.2":
    equipment: ["{equipment}"]
  "12.16.1.3":
    conditions: true
    steps:
      - "Carry out the emission test as follows: {setup.procedure}"
      - "Record the emissions measured at each frequency and the gyro's state during the test."
    record: ["The emission levels against frequency, with the limits of the test standard."]
  "12.16.2.1":
    text: ["{purpose}"]
  "12.16.2.2":
    equipment: ["{equipment}"]
  "12.16.2.3":
    conditions: true
    steps:
      - "Carry out the acoustic test as follows: {setup.procedure}"
      - "Record the sound level measured and where the microphone was."
    record: ["The sound levels measured, with the weighting used."]

  # 12.17
  "12.17.1.1":
    text: ["{purpose}"]
  "12.17.1.2":
    equipment: ["{equipment}"]
  "12.17.1.3":
    steps:
      - "Check the gyro's scale factor and bias (12.9, 12.11) before the exposure."
      - "Expose the gyro to the environment as follows: {setup.procedure}"
      - "Check the scale factor and bias again after the exposure, and during it where the gyro is to operate in that environment."
    record: ["The environment applied, the gyro's state during it and the checks before, during and after."]

  # 12.18
  "12.18.1.1":
    text: ["Checks how far the scale factor and bias move while the gyro sits in storage or dormant, and that it still works to its specification afterwards."]
  "12.18.1.2":
    equipment:
      - "Rate table"
      - "Gyro mounting fixture"
      - "Equipment that measures and records the gyro output"
  "12.18.1.3":
    setup: ["Set the gyro up for the checks at the start and at the end as 12.9.3 and 12.11.3 describe."]
    steps:
      - "Measure the scale factor (12.9) and the bias (12.11)."
      - "Either store the packaged gyro in its storage environment (which may include vibration, shock, temperature cycles or other non-operating stresses) for {setup.storage_period}, or keep it dormant and unpowered (its temperature at the operating point or elsewhere, with any periodic stresses) for {setup.dormant_period}."
      - "At the end of the period, measure the scale factor and the bias again; other parameters may be measured too, bearing in mind that removing the gyro from its fixture disturbs the misalignment."
    record: ["The scale factor and bias before and after, and the environment of the period."]
  "12.18.1.4":
    compute: ["Compute the change of the scale factor and of the bias over the period."]
  "12.18.2.1":
    text: ["Checks how far the gyro's parameters drift over its operating life, and that it keeps working to its specification all the while."]
  "12.18.2.2":
    equipment:
      - "Rate table"
      - "Gyro mounting fixture"
      - "Equipment that measures and records the gyro output"
  "12.18.2.3":
    setup: ["Set the gyro up as 12.9.3 and 12.11.3 describe."]
    steps:
      - "Operate the gyro continuously, switching it off and on only for the cycles of {setup.cycles_clause}."
      - "Every {setup.check_interval}, for {setup.duration}, measure the scale factor (12.9) and the bias (12.11)."
      - "Keep count of the operating hours and the on-off cycles until the life of {setup.completion_clause} is reached."
    record: ["The operating hours, the on-off cycles and each scale factor and bias check."]
  "12.18.2.4":
    compute: ["Find the largest change of the scale factor and of the bias over the operating life; changes of misalignment, linearity or other parameters may be judged too."]

  # 12.19
  "12.19.1":
    text: ["Estimates the MTBF from a representative sample of gyros."]
  "12.19.2":
    equipment:
      - "Mounting fixture holding several gyros (on a rate table, where the test runs with the operating life test)"
      - "Equipment that measures and records the gyro outputs"
  "12.19.3":
    setup: ["Mount the sample of gyros in the reliability fixture. Before the test, agree with the user which parameters are watched, what counts as a failure (a gyro that no longer meets 5.3 fails), what is recorded and for how long; accelerated testing needs an agreed table of stresses against ageing."]
    steps:
      - "Operate the gyros, switching them off and on for the cycles of {setup.cycles_clause}."
      - "Check the watched parameters at the agreed times."
      - "For each failure, record the gyro, the kind of failure and the operating time at which it happened."
    record: ["The operating hours of each gyro and every failure with its time and kind."]
  "12.19.4":
    compute: ["Compute the MTBF from the total operating hours and the failures, at the stated confidence[ ({X.6.4.2.confidence:project.reliability_confidence})]."]
