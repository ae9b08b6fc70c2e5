"""The thesis's physical models of the craft, its fan and its sea, built on the general layers.

:mod:`hoverlib.craft.static`
    Chapter 5: flow rate (Eq 5.1), effective area, hover gap (Eq 5.3);
:mod:`hoverlib.craft.heave`
    Chapter 7, Appendices C and F: the heave models, the loop of Fig 7.10, the
    direction-dependent damping, the whirling arm's solid waves;
:mod:`hoverlib.craft.compressible_heave`
    Appendices C and F: heave with a compressible cushion;
:mod:`hoverlib.craft.lumped_parameter`, :mod:`hoverlib.craft.transmission_line`
    Appendices A and B: the fan-loop-cushion air path;
:mod:`hoverlib.craft.control_system`
    Chapter 2: the heave control system as python-control interconnections;
:mod:`hoverlib.craft.scaling`
    §2.3.1, §4.1.2: what Froude scaling in the arm's field leaves wrong (the
    cushion's adiabatic stiffness, the skirt fabric's strain);
:mod:`hoverlib.craft.sea`
    Chapter 8: the Pierson-Moskowitz spectrum (Eq 8.15) and the sea filters (Eqs 8.17a-8.19);
:mod:`hoverlib.craft.surrogate`
    the surrogate experiments of Chapter 7 (simulated traces, seeded noise);
:mod:`hoverlib.craft.arm_speed`
    the whirling-arm speed of a full-scale speed: Froude scaling in earth gravity or
    in the arm's field from the hover balance.
"""
