# Jupyter Book 1 (Sphinx) configuration. Everything the site needs is bundled:
# MathJax comes from sphinx-mathjax-offline, no launch buttons, no CDN.
title: "Heave control of an amphibious hovercraft — an executable replication"
author: "The heave-control replication team"
copyright: "2026"
only_build_toc_files: true
exclude_patterns: ["_build", "_ext", "errata/*", "**.ipynb_checkpoints", "README.md"]

# Notebooks are executed at build through jupyter-cache: a notebook is re-executed
# when its code cells change, and `make book` empties the cache whenever hoverlib,
# data/, benchmarks/results/ or environment.txt change (tools/cache_key.py), so a
# cached output never hides a re-derivation.
execute:
  execute_notebooks: cache
  timeout: 300
  allow_errors: false
  stderr_output: error

parse:
  myst_enable_extensions:
    - amsmath
    - dollarmath
    - colon_fence
    - deflist

# Bibliography: book/references.bib (how to add an entry: the comments at its top).
bibtex_bibfiles:
  - references.bib

# The public address of the repository, shown with the provenance line of every page and of the
# PDF. Unset (""): no public address is published yet, and the pages say so.
repository:
  url: ""

html:
  use_repository_button: false
  use_issues_button: false
  use_edit_page_button: false
  use_download_button: true
  use_multitoc_numbering: false
  home_page_in_navbar: true
  baseurl: ""
  extra_footer: "Rebuilt from the thesis text alone; every number is checked by the test suite (see the Scorecard)."

launch_buttons:
  notebook_interface: ""
  binderhub_url: ""
  jupyterhub_url: ""
  thebe: false
  colab_url: ""

latex:
  latex_documents:
    targetname: book.tex

sphinx:
  local_extensions:
    hoverbook: _ext
  config:
    # jupyter-book's default extensions (sphinx_jupyterbook_latex is added by jupyter-book) without sphinx_thebe: the book has
    # no live kernel, and sphinx-thebe's inline script named a CDN (unpkg)
    extensions:
      - sphinx_togglebutton
      - sphinx_copybutton
      - myst_nb
      - jupyter_book
      - sphinx_comments
      - sphinx_external_toc
      - sphinx.ext.intersphinx
      - sphinx_design
      - sphinx_book_theme
      - sphinx-mathjax-offline
      - sphinxcontrib.bibtex
      - hoverbook
      # the API reference of the general layers (api_reference.md), from their numpydoc docstrings; these go in
      # this list, not in `sphinx: extra_extensions`: jupyter-book resets the list to its defaults when that key
      # is set, and `config: extensions` above replaces it whole
      - sphinx.ext.autodoc
      - sphinx.ext.autosummary
      - sphinx.ext.napoleon
    html_show_copyright: false
    # no general index or module index pages: the API reference lists its members itself, and the site has search
    html_use_index: false
    html_domain_indices: false
    # citations read "(Pierson and Moskowitz, 1964)"
    bibtex_reference_style: author_year
    # the theme reads its initial colour mode from this context value; unset, a fresh
    # browser profile logged "Got invalid theme mode: . Resetting to auto."
    html_context:
      default_mode: light
    # captions name the thesis figure ("Fig. 7.12 rebuilt ..."), equations carry the
    # thesis's \tag{...}: Sphinx's own figure and equation numbers would contradict them
    numfig: false
    # text/markdown outputs are MyST (the captions of hoverlib.ledger.plotting figures are directives)
    nb_render_markdown_format: myst
    nb_execution_show_tb: true
    nb_execution_raise_on_error: true
    suppress_warnings: ["mystnb.unknown_mime_type"]
    # the API reference: signatures without type hints (the docstrings give the types), members in source order,
    # numpydoc sections by napoleon, no stub pages (autosummary tables link to the objects on the page)
    autodoc_typehints: none
    autodoc_member_order: bysource
    autodoc_default_options:
      exclude-members: "__init__, __call__, __iter__, __post_init__, __str__, __repr__"
    autosummary_generate: false
    napoleon_google_docstring: false
    napoleon_numpy_docstring: true
    napoleon_use_param: false
    napoleon_use_rtype: false
    napoleon_use_ivar: false
    # offline build: numpy, scipy, python-control, pandas, matplotlib and the plain-word types of numpydoc
    # ("array_like", "float") have no inventory to link to; a reference into hoverlib must resolve
    nitpick_ignore_regex:
      - ["py:.*", "(numpy|np|scipy|control|pandas|pd|matplotlib|mpmath|sympy)(\\..*)?"]
      - ["py:class", "(?!hoverlib\\.).*"]
    html_theme_options:
      use_download_button: true
      use_fullscreen_button: false
      launch_buttons: {}
      navigation_with_keys: false
