# Jupyter Book 1.x configuration of 《四元数与三维旋转》.
title: 四元数与三维旋转
author: quatrot 作者组
copyright: "2026"
logo: ""
language: zh_CN

# Only the pages listed in _toc.yml are built; everything else in the
# repository (the package, the tests, the virtual environment) is not a page.
only_build_toc_files: true
exclude_patterns:
  - .venv/*
  - _build/*
  - src/*
  - tests/*
  - benchmarks/*
  - README.md
  - "**/.ipynb_checkpoints/*"

# The build never runs a notebook: the site shows exactly the outputs that
# nbval has just re-computed and compared in `make test`.
execute:
  execute_notebooks: "off"

parse:
  myst_enable_extensions:
    - amsmath
    - dollarmath
    - colon_fence
    - deflist
    - substitution

html:
  use_repository_button: false
  use_issues_button: false
  use_edit_page_button: false

sphinx:
  extra_extensions:
    - sphinx_proof
  config:
    # Sources are offered for download under their own name: book/01-complex.ipynb,
    # not book/01-complex.ipynb.txt.
    html_sourcelink_suffix: ""
    html_show_copyright: true
    nitpicky: true
    # Each page's download button offers the notebook itself.
    html_theme_options:
      use_download_button: true
