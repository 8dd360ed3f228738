# Hooks for other repositories: https://pre-commit.com/#creating-new-hooks
# Validates system files (parse, schema, names, expressions; no derivation) with `lagrange check`.
# By default it runs on *.yaml/*.yml files inside a folder named `systems`; set `files:` in your
# .pre-commit-config.yaml to match where your system files live.
- id: lagrange-check
  name: lagrange check
  description: Validate mechanical-system YAML files for lagrange-cli.
  entry: lagrange check
  language: python
  files: (^|/)systems/.*\.ya?ml$
