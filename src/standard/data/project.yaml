# The project part: parameters cvgspec's checks, templates and simulations need that IEEE Std 1431-2004
# gives no blank for. Ids are "X.<clause the parameter belongs to>.<name>"; nothing here is the
# standard's. Each is a single blank, at an absolute path.
clauses:
  - {id: X.document.title, title: "Specification title", role: project, summary: "The title of the specification document, printed on every rendered page.", blanks: [{path: document.title, name: "title", kind: text}]}
  - {id: X.document.revision, title: "Specification revision", role: project, summary: "The revision letter or number of the specification document.", blanks: [{path: document.revision, name: "revision", kind: text}]}
  - {id: X.document.date, title: "Specification date", role: project, summary: "The issue date of this revision (ISO 8601, e.g. 2026-12-13); the only date the rendered documents show.", blanks: [{path: document.date, name: "date", kind: text}]}
  - id: X.document.revisions
    title: Revision record
    role: project
    summary: "The revisions of the specification, oldest first: letter, date, what changed and who approved it; the last letter is the current revision."
    blanks:
      - {path: document.revisions.0.letter, name: "revision letter", kind: text}
      - {path: document.revisions.0.date, name: "revision date", kind: text}
      - {path: document.revisions.0.description, name: "description of the change", kind: text}
      - {path: document.revisions.0.approved_by, name: "approved by", kind: text}
  - id: X.document.approvals
    title: Approvals
    role: project
    summary: "The roles that approve the document and who holds each; the documents print an empty signature cell for each."
    blanks:
      - {path: document.approvals.0.role, name: "approval role", kind: text}
      - {path: document.approvals.0.name, name: "name", kind: text}
  - {id: X.document.distribution, title: "Distribution statement", role: project, summary: "Who may receive the documents; printed on every page of every document.", blanks: [{path: document.markings.distribution, name: "distribution statement", kind: text}]}
  - id: X.document.export_control
    title: Export control
    role: project
    summary: "The export-control regime of the documents and the gyro's classification under it; printed on every page of every document."
    blanks:
      - {path: document.markings.export_control, name: "export control regime", kind: choice, choices: [itar, ear, none]}
      - {path: document.markings.export_classification, name: "USML category or ECCN", kind: text}
  - {id: X.document.proprietary, title: "Proprietary notice", role: project, summary: "The owner's notice on disclosure; printed on every page of every document.", blanks: [{path: document.markings.proprietary, name: "proprietary notice", kind: text}]}
  - {id: X.5.1.mode, title: "Operating mode", role: project, summary: "Open-loop, force-rebalance or whole-angle operation (1.3 defines the modes; no clause asks for it).", blanks: [{path: gyro.mode, name: "operating mode", kind: choice, choices: [open-loop, force-rebalance, whole-angle]}]}
  - {id: X.5.1.output, title: "Output type", role: project, summary: "The output type that selects the 8.3 model equation form.", blanks: [{path: gyro.output, name: "output type", kind: choice, choices: [analog, digital, frequency, ratiometric, incremental-angle]}]}
  - {id: X.5.1.quality_factor, title: "Resonator quality factor", role: project, summary: "Quality factor of the sense-mode resonance (for run-down and bandwidth checks).", blanks: [{path: project.quality_factor, name: "quality factor", kind: value}]}
  - {id: X.5.3.12.damping_mismatch, title: "Resonator damping mismatch", role: project, summary: "Difference of the two principal damping rates over their mean, τ·Δ(1/τ) (about Δτ/τ), for the damping-asymmetry checks and simulations.", blanks: [{path: project.damping_mismatch, name: "damping mismatch", kind: value, units: ["%", ppm]}]}
  - {id: X.5.3.11.bandwidth, title: "Bandwidth", role: project, summary: "Numeric bandwidth beside the 5.3.11 limit figure (-3 dB or -90 deg frequency).", blanks: [{path: project.bandwidth, name: "bandwidth", kind: value, units: [Hz]}]}
  - {id: X.5.3.11.bandwidth_definition, title: "Bandwidth definition", role: project, summary: "Which of the two common definitions of 5.3.11 the bandwidth uses.", blanks: [{path: project.bandwidth_definition, name: "bandwidth definition", kind: choice, choices: [minus-3-db-gain, minus-90-deg-phase]}]}
  - {id: X.5.5.6.word_length, title: "Output word length", role: project, summary: "Bits of a digital output word.", blanks: [{path: project.word_length, name: "word length", kind: value}]}
  - {id: X.5.5.6.output_swing, title: "Analog output swing", role: project, summary: "Full-scale range of an analog output.", blanks: [{path: project.output_swing, name: "output swing", kind: range, units: [V]}]}
  - {id: X.5.5.6.data_rate, title: "Output data rate", role: project, summary: "Rate at which output samples or words are delivered.", blanks: [{path: project.data_rate, name: "data rate", kind: value, units: [Hz]}]}
  - {id: X.11.latitude, title: "Test-site latitude", role: project, summary: "Latitude of the test site (earth-rate component along the input axis).", blanks: [{path: project.latitude, name: "latitude", kind: value, units: [deg]}]}
  - {id: X.11.table_rate_accuracy, title: "Rate-table rate accuracy", role: project, summary: "Relative accuracy of the rate table's rate (for scale factor testability).", blanks: [{path: project.table_rate_accuracy, name: "rate accuracy", kind: value, units: [ppm, "%"]}]}
  - {id: X.11.fixture_alignment, title: "Mounting and fixture alignment accuracy", role: project, summary: "Alignment accuracy of the mounting fixture to the table axis (for misalignment testability).", blanks: [{path: project.fixture_alignment, name: "fixture alignment accuracy", kind: value, units: [arcsec, urad, mrad]}]}
  - {id: X.6.4.2.confidence, title: "Reliability confidence level", role: project, summary: "Confidence level at which the demonstration test of 6.4.2 shows the MTBF.", blanks: [{path: project.reliability_confidence, name: "confidence level", kind: value, units: ["%"]}]}
  - {id: X.5.3.8.threshold, title: "Run-down threshold", role: project, summary: "Amplitude, as a fraction of the operating amplitude, at which 12.14 counts the vibration as run down (12.14.4 leaves the small threshold open).", blanks: [{path: project.run_down_threshold, name: "run-down threshold", kind: value, units: ["%", ppm]}]}
  - {id: X.5.3.3.2.noise_density, title: "Rate noise density", role: project, summary: "Square root of the two-sided rate noise PSD where the writer states it beside N of 5.3.3.2.a (coherence check).", blanks: [{path: project.rate_noise_density, name: "rate noise density", kind: value, units: ["(deg/h)/sqrt(Hz)"]}]}
  - {id: X.5.3.3.2.rate_noise, title: "Rate noise in the bandwidth", role: project, summary: "Standard deviation of the output rate noise in the bandwidth of 5.3.11, where the writer states it beside N (coherence check).", blanks: [{path: project.rate_noise, name: "rate noise", kind: value, units: [deg/h, deg/s]}]}
  - {id: X.12.15.frequencies, title: "Transfer function test frequencies", role: project, summary: "Lowest and highest table oscillation frequency of the 12.15.3 transfer function test (12.15.3 leaves the frequencies open).", blanks: [{path: project.transfer_function_frequencies, name: "test frequency range", kind: range, units: [Hz]}]}
