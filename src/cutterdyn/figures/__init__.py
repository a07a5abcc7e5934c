"""The figures: one style and save policy (``style``), one module per figure subject
(``stability``, ``cases``, ``diagrams``, ``chi``, ``basins``, ``chart``). They draw from plain
arrays and mappings, so they import no analysis."""
