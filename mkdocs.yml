# The documentation site: `make docs` builds it into site/ (`mkdocs serve` to browse it while editing).
# tests/test_docs.py builds it with --strict, so a broken link or a page missing from the index fails the tests.
site_name: drive_irl
site_description: Driving-behaviour inverse reinforcement learning on traffic simulators (highway-env, SUMO)
docs_dir: docs
site_dir: site
theme:
  name: mkdocs
# no `nav:` on purpose: every page in docs/ is in the site; docs/index.md links each one (tested)
validation:
  omitted_files: warn
  absolute_links: warn
  unrecognized_links: warn
  anchors: warn
markdown_extensions:
  - toc:
      permalink: true
  - tables
  - fenced_code
