"""The ``kickplan`` command line (see :mod:`kickplan.cli.main`)."""
