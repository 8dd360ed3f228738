# The documentation site: mkdocs build --strict (the docs extra: pip install '.[docs]').
# A broken link, a bad anchor or a page missing from the nav fails the build.
site_name: lagrange-cli
site_description: Equations of motion from a short YAML description of a mechanical system
docs_dir: docs
site_dir: site
theme:
  name: material
  features:
    - navigation.sections
    - content.code.copy
hooks:
  - scripts/mkdocs_hooks.py
markdown_extensions:
  - admonition
  - tables
  - toc:
      permalink: true
  - pymdownx.arithmatex:
      generic: true
  - pymdownx.superfences
  - pymdownx.highlight
extra_javascript:
  - javascripts/mathjax.js
  - https://cdn.jsdelivr.net/npm/mathjax@3/es5/tex-mml-chtml.js
validation:
  nav:
    omitted_files: warn
    not_found: warn
    absolute_links: warn
  links:
    not_found: warn
    anchors: warn
    absolute_links: warn
    unrecognized_links: warn
not_in_nav: |
  /gallery/*.md
nav:
  - Home: index.md
  - The system file:
      - system-file.md
      - units.md
      - rigid-bodies.md
      - editors.md
  - The command line:
      - cli.md
      - reference.md
  - Physics:
      - physics.md
      - analysis.md
      - steps.md
  - Numbers and code:
      - simulate.md
      - codegen.md
      - animate.md
  - Many files and CI:
      - batch.md
      - ci.md
  - Python:
      - interop.md
  - performance.md
  - testing.md
  - Gallery: gallery/index.md
