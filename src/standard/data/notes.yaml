# Places where IEEE Std 1431-2004 does not agree with itself, and what cvgspec does about each.
# Annex C stays as printed (annex_c.yaml) except for the plain misprint of the first note; every other
# resolution is applied by the trace, the checks or the catalog layout, as each note says.
notes:
  - clauses: ["5.8.2", "6.6.19"]
    issue: Annex C gives the test method of 5.8.2 (MTBF) as "6.19", a clause that does not exist; the reliability test is 6.6.19.
    resolution: Plain misprint. The compliance row of 5.8.2 lists 6.6.19.

  - clauses: ["6.2.1", "6.6.10", "6.6.12.1"]
    issue: The acceptance list of 6.2.1 calls 6.6.10 "Input Rate Test Series", where 6.6 and Annex C call it the input rate limits test, and 6.6.12.1 "Input Axis Misalignment (Nominal)", where 6.6 has "Misalignment (nominal)".
    resolution: Test methods are referred to by id. The catalog keeps the 6.6 title; the acceptance list stores ids only.

  - clauses: ["12.2.4", "5.5.11", "6.6.17.15", "6.6.2"]
    issue: Part II has an ESD withstand procedure (12.2.4) inside the electrical examination, but 6.6 has no ESD test method, and Annex C verifies the ESD requirement 5.5.11 with 6.6.17.15 (electromagnetic fields), whose procedure is the environmental outline 12.17.
    resolution: The compliance row of 5.5.11 stays 6.6.17.15 (procedure 12.17), as printed. The blanks of 12.2.4 sit under the electrical examination node (tests.examination_electrical.esd), the 6.6 method whose procedure 12.2 contains 12.2.4, so a writer can detail the ESD test there.

  - clauses: ["5.3.2.1.1", "5.3.2.1.2", "6.6.9.2.1", "6.6.9.2.2", "12.9.4.2.1", "12.9.4.2.2"]
    issue: Linearity and asymmetry swap places. In 5.3.2.1 and 12.9.4.2 linearity is .1 and asymmetry .2; in 6.6.9.2 asymmetry is .1 and linearity .2.
    resolution: Matched by subject, as Annex C does. 6.6.9.2.1 (asymmetry) is carried out by 12.9.4.2.2 and verifies 5.3.2.1.2; 6.6.9.2.2 (linearity) by 12.9.4.2.1 and verifies 5.3.2.1.1.

  - clauses: ["5.3.2.2.1", "12.9.4.3.1"]
    issue: 5.3.2.2.1 limits the total scale factor change in ppm from its value at a reference temperature over a range, while 12.9.4.3.1 reduces the data to a sensitivity, the largest change divided by the temperature range (ppm per degC).
    resolution: The requirement stays a total change in ppm. A measured or simulated sensitivity is compared after multiplying it by the width of the 5.3.2.2.1 range; a result reported per degC is converted the same way.

  - clauses: ["5.3.2.2.2", "12.9.4.3.2"]
    issue: In the same way, 5.3.2.2.2 limits the scale factor change in ppm at one constant acceleration, while 12.9.4.3.2 computes a change per unit acceleration over the tested range.
    resolution: The requirement stays a change in ppm at the stated acceleration; a sensitivity is multiplied by that acceleration before comparison.

  - clauses: ["12.12.4.1", "8.3", "5.3.2"]
    issue: The misalignment formula of 12.12.4.1 divides the gyro output difference by a scale factor S expressed as output per unit rate, but the nominal scale factor S0 of 8.3 is rate per unit output (5.3.2 allows either form).
    resolution: cvgspec keeps S0 of 8.3 (rate per output) everywhere. The misalignment is computed by multiplying the output difference by S0, which is the same as dividing by S = 1/S0; a 5.3.2 value given in the inverse form is inverted on load.

  - clauses: ["8.3", "5.3.2"]
    issue: 5.3.2 gives scale factor units per second ((deg/s)/V, (deg/s)/Hz) while 8.3 states S0 per hour ((deg/h)/V, (deg/h)/LSB, (deg/h)/Hz); for whole angle mode 8.3 gives S0 in deg/LSB, so S0 times the pickoff angle change per time is in deg/s while I and D are stated in deg/h.
    resolution: Units are a matter of dimension only. Every scale factor unit of the right dimension is accepted, values are converted to SI internally, and the model equation is evaluated in consistent units.

  - clauses: ["5.3.3.1.2.l", "8.3"]
    issue: For the pickoff-asymmetry term the standard says that multiplying the angle random walk sensitivity by the square root of mission time (open loop), or the angle white noise sensitivity by the square root of the vibration bandwidth (whole angle), gives a drift rate; both products are angles, not rates.
    resolution: The products are treated as the angle error the broadband vibration adds (an angle random walk contribution in open loop, an angle white noise in whole angle mode). Simulation adds the term to the noise, not to the drift rate E.

  - clauses: ["5.3.3.1.2.f", "5.3.3.1.2.j", "8.3"]
    issue: Items f) (coning) and j) (eigenfrequencies) of 5.3.3.1.2 describe the same excitation, random vibration around any eigenfrequency; 8.3 distinguishes them as coning at a resonance (Dc) and a structural resonance (DSR).
    resolution: Both are kept as separate blanks. f) is the rectified coning drift, j) the structural-resonance sensitivity, following the terms of 8.3.

  - clauses: ["5.6.4.4", "6.6.9.3.1", "6.6.17.1"]
    issue: Annex C verifies the temperature environment 5.6.4.4 with 6.6.9.3.1 (scale factor temperature sensitivity) and gives the environmental temperature test 6.6.17.1 no requirement at all.
    resolution: The compliance row stays as printed. The trace also accepts 6.6.17.1 as verifying 5.6.4.4, so including the temperature environment test is not reported as a test without a requirement.

  - clauses: ["6.6.11.1.1", "6.6.11.2", "5.3.3.1.1", "5.3.3.2"]
    issue: 6.6 asks that no test method be listed without a clause-5 requirement, yet no Annex C row uses 6.6.11.1.1 (bias repeatability) or 6.6.11.2 (measurement noise).
    resolution: The trace links 6.6.11.1.1 to 5.3.3.1.1 (whose item b) is the bias repeatability) and 6.6.11.2 to 5.3.3.2 (random drift, which may be stated as the output standard deviation in a band).

  - clauses: ["5.3.3.2", "6.6.11.3", "6.6.11.3.1", "6.6.11.3.2", "6.6.11.3.3", "6.6.11.3.4", "5.3.3.1.2", "6.6.11.1.2"]
    issue: Annex C has rows for 5.3.3.2 and 5.3.3.1.2 only, not for their lettered items, and never uses 6.6.11.3.1 to 6.6.11.3.4 (ARW, bias instability, rate random walk, ramp).
    resolution: The trace links 5.3.3.2 a) to d) to 6.6.11.3.1 to 6.6.11.3.4, items e) and f) to 6.6.11.3, and every item of 5.3.3.1.2 to 6.6.11.1.2, inheriting the row of the enclosing clause.

  - clauses: ["6.6.12.3", "12.12"]
    issue: 6.6.12.3 (alignment sensitivities) has no subclause in the alignment procedure 12.12, which only measures the nominal misalignment and its repeatability.
    resolution: The procedure of 6.6.12.3 is 12.12 as a whole; the writer describes the environmental repetitions of 12.12.3.1.

  - clauses: ["6.6.17.19", "12.17"]
    issue: 6.6.17.19 ("Other") and 6.6.17.1 have no Annex C row; the environmental procedures of 12.17 are only an outline (purpose, equipment, setup and procedure, results) with no numbered procedure per environment.
    resolution: Every 6.6.17.x is carried out by 12.17. The outline's four blanks are repeated under each environment's test node (tests.environment.<environment>.purpose, .equipment, .setup.procedure, .results.requirement). A 6.6.17.19 test needs a writer-added requirement (verifies link).

  - clauses: ["5.3.10", "6.6.16"]
    issue: 5.3.10 is about mechanical isolation against vibration; Annex C titles it "Mechanical Isolation (radiated signals)" and verifies it with 6.6.16 (generated fields).
    resolution: The compliance row stays as printed; the catalog keeps the clause-5 title.

  - clauses: ["6.1", "6.2.2.2"]
    issue: 6.1 lists three classes of tests (acceptance, qualification, reliability), but 6.2.2 adds sample tests run on gyros chosen by a sampling plan.
    resolution: The catalog has four test classes; "sample" is described by 6.2.2.2.

  - clauses: ["5.3.3.2.e", "8.3"]
    issue: 8.3 includes the quantization term DRQ in every output form, while 5.3.3.2 says an analog-output gyro has no quantization noise.
    resolution: The quantization coefficient Q applies only to outputs that are quantized (digital, frequency, incremental angle, whole angle); for an analog output the check treats 5.3.3.2 e) as not applicable.

  - clauses: ["5.3.2.1.5", "12.9.4.2.5", "12.9.3.2.1"]
    issue: 12.9.4.2.5 reduces temperature hysteresis from the tests of 12.9.3.1, which run at one temperature; only the temperature repetitions of 12.9.3.2.1 can show a temperature hysteresis.
    resolution: Temperature hysteresis is reduced from the 12.9.3.2.1 runs taken on a rising and then falling sequence of temperatures; rate hysteresis from the 12.9.3.1 tabulation.

  - clauses: ["5.3.2.1.3", "5.3.2.1.4", "12.9.4.2.3", "12.9.4.2.4"]
    issue: Repeatability (between periods of operation) and stability (over a stated time of continuous operation) are both reduced from the single test series of 12.9.3.1, which defines neither the repetitions nor the duration.
    resolution: Repeatability uses repetitions of 12.9.3.1 separated by the events listed in 5.3.2.1.3; stability uses repeated 12.9.3.1 measurements during one continuous run as long as the 5.3.2.1.4 period.

  - clauses: ["5.3.1"]
    issue: 5.3.1 prints a single "±" blank for the input rate limits but says the positive and negative limits need not be equal and that several ranges may be given.
    resolution: Each range item has a positive and a negative limit blank.

  - clauses: ["5.3", "11.1.2.1", "5.4.4", "5.5.7"]
    issue: Many blanks print as two blanks joined by "+" ("____ + ____ [g]", "within + ____ degC/min") where the text elsewhere writes "±"; the extracted text loses the distinction.
    resolution: Two blanks joined by "+" or "±" are one tolerance blank (nominal ± tolerance); a lone "within ±" bound is a value blank.

  - clauses: ["12.8.1.3"]
    issue: The temperature sensor procedure lists the further chamber temperatures as "____ and ____ + ____ degC", three blanks for two temperatures.
    resolution: The chamber temperatures are one list of nominal ± tolerance items (setup.temperatures).

  - clauses: ["5.5.6"]
    issue: In Figure 2 the ratio rows t1/t2 and t2/T leave their units column blank, and t2/T has a minimum while t1/t2 does not.
    resolution: The ratios are dimensionless (units 1 or %, open); blanks follow the printed columns (t1/t2 maximum only, t2/T maximum and minimum).

  - clauses: ["12.9.2"]
    issue: The equipment list of 12.9.2 skips item d).
    resolution: Plain misprint with no effect on the data; the catalog does not number equipment items.

  - clauses: ["12.2.4", "5.5.11", "4.2.2"]
    issue: 12.2.4 cites "IEC 1000-4-2" and 5.5.11 "AEC Q100-003", while 4.2.2 lists CEI/IEC 61000-4-2 and "CDF-AEF-Q100-003".
    resolution: The same documents under old and new numbers; templates use the 4.2.2 spellings IEC 61000-4-2 and AEC-Q100-003.

  - clauses: ["12.16.2", "4.2.1"]
    issue: 12.16.2 cites MIL-STD-740 for acoustic noise, a standard clause 4 does not list.
    resolution: A writer who uses it lists it under 4.2.1; no check depends on it.

  - clauses: ["5.5.9", "12.2.3.3"]
    issue: 5.5.9 states the dielectric test time as nominal ± tolerance, 12.2.3.3 as one hold time.
    resolution: The hold time of 12.2.3.3 is a single value that must lie within the 5.5.9 tolerance.

  - clauses: ["6.6.8", "6.6.9", "6.6.11", "6.6.12"]
    issue: Annex C cites the drift rate and alignment test series (6.6.11, 6.6.12) as tests of their own but never the operating temperature and scale factor series (6.6.8, 6.6.9), only their subtests.
    resolution: A test series verifies what its included subtests verify; a series node with no subtest of its own included verifies the requirements its Annex C rows name, if any.
