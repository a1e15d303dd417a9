"""The report generator behind ``make figures`` / ``make tables`` (see :mod:`pipeline.report`)."""
