# Mirrors the thesis: front matter, Chapters 1-10 (numbered: 1 numbers the chapter
# pages only, so the thesis's own section numbers in the headings stand alone),
# Appendices A-G, then how to use hoverlib on another problem, then the book's own apparatus.
format: jb-book
root: intro
parts:
  - caption: Chapters
    numbered: 1
    chapters:
      - file: ch01_introduction
      - file: ch02_control_philosophy
      - file: ch03_parameter_identification
      - file: ch04_model_and_rigs
      - file: ch05_static_measurements
      - file: ch06_system_performance
      - file: ch07_dynamic_analysis
      - file: ch08_future_design
      - file: ch09_system_synthesis
      - file: ch10_conclusions
  - caption: Appendices
    numbered: false
    chapters:
      - file: appA_lumped_parameter
      - file: appB_transmission_line
      - file: appC_heave_motion
      - file: appD_time_domain
      - file: appE_powell
      - file: appF_modified_heave
      - file: appG_wiener
      - file: tables_8_1_to_8_3
      - file: table_a
  - caption: Using hoverlib
    numbered: false
    chapters:
      - file: user_guide
      - file: api_reference
  - caption: Apparatus
    numbered: false
    chapters:
      - file: scope
      - file: notation
      - file: errata
      - file: scorecard
      - file: references
      - file: status
