"""Claims, one module per thesis chapter or scene.

A module here holds the ``@claim`` functions of one chapter or scene (each pairs a
prediction from :mod:`theory` with a measurement from :mod:`verification.measurements`)
together with the parameter choices and resolutions they use. Its figures live in
:mod:`verification.figures` under the same module name.

Naming is ordering: modules are named ``ch<N>_<scene>`` and the CLI imports them in name
order (:func:`verification.claim_modules`), which is the order of the report. A new chapter
or scene is a new module here; nothing else needs to list it.

================================  ===========================================================
``ch2_flows``                     a filament in shear and extensional flow (2.5.1, 2.6.1)
``ch2_stability``                 fluctuations, stretch-coil transition (2.6.1-2.6.2, app. A)
``ch4_sedimentation``             a sedimenting weakly flexible filament (4.3)
``ch4_sedimentation_buckling``    buckling of a sedimenting filament (4.4)
``ch5_suspension``                stability of a sedimenting suspension (5.3)
================================  ===========================================================
"""

__all__: list[str] = []
