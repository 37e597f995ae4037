# GitHub Actions workflow for a specification repository (copy to .github/workflows/cvgspec.yml).
# On every pull request: check every specification as a release, show the findings as annotations
# (SARIF upload to code scanning), and render the documents as a build artifact.
name: cvgspec

on:
  pull_request:
  push:
    branches: [main]

permissions:
  contents: read
  security-events: write # upload-sarif

env:
  # The cvgspec version the repository is written against; pin it so a new release cannot change
  # a green check into a red one unannounced.
  CVGSPEC_VERSION: "0.1.0"
  # Where your organization hosts cvgspec's source (it is not published on crates.io).
  CVGSPEC_GIT: "https://github.com/your-org/cvgspec"
  # The specifications to check: a glob relative to the repository root.
  SPECS: "specs/*.yaml"

jobs:
  check:
    runs-on: ubuntu-latest
    steps:
      - uses: actions/checkout@v4
      - uses: dtolnay/rust-toolchain@stable
      - uses: actions/cache@v4
        with:
          path: ~/.cargo/bin/cvgspec
          key: cvgspec-${{ env.CVGSPEC_VERSION }}
      - name: Install cvgspec
        run: command -v cvgspec || cargo install --locked --git "$CVGSPEC_GIT" --tag "v$CVGSPEC_VERSION" cvgspec
      - name: Check (SARIF)
        # Exit 1 means findings: record it, upload the annotations, then fail the job below.
        # Exit 2 (unreadable file, bad arguments) and 101 (internal error) fail at once.
        id: check
        shell: bash
        run: |
          set +e
          cvgspec check --release --format sarif $SPECS > cvgspec.sarif
          code=$?
          echo "code=$code" >> "$GITHUB_OUTPUT"
          if [ "$code" -ne 0 ] && [ "$code" -ne 1 ]; then exit "$code"; fi
      - name: Upload findings to code scanning
        if: always() && steps.check.outputs.code != ''
        uses: github/codeql-action/upload-sarif@v3
        with:
          sarif_file: cvgspec.sarif
          category: cvgspec
      - name: Fail on findings
        if: steps.check.outputs.code == '1'
        run: |
          cvgspec check --release $SPECS
          exit 1

  render:
    runs-on: ubuntu-latest
    needs: check
    steps:
      - uses: actions/checkout@v4
      - uses: dtolnay/rust-toolchain@stable
      - uses: actions/cache@v4
        with:
          path: ~/.cargo/bin/cvgspec
          key: cvgspec-${{ env.CVGSPEC_VERSION }}
      - name: Install cvgspec
        run: command -v cvgspec || cargo install --locked --git "$CVGSPEC_GIT" --tag "v$CVGSPEC_VERSION" cvgspec
      - name: Render
        shell: bash
        run: |
          for spec in $SPECS; do
            name=$(basename "$spec" .yaml)
            cvgspec render "$spec" --out "rendered/$name"
          done
      - uses: actions/upload-artifact@v4
        with:
          name: specification-documents
          path: rendered/
