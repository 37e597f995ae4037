# pre-commit (https://pre-commit.com) entry for a specification repository: copy into
# .pre-commit-config.yaml. It runs `cvgspec check` on the staged YAML specifications with the
# cvgspec on PATH; commits fail on errors (exit 1), not on warnings.
repos:
  - repo: local
    hooks:
      - id: cvgspec-check
        name: cvgspec check
        entry: cvgspec check --quiet
        language: system
        files: ^specs/.*\.ya?ml$
        pass_filenames: true
