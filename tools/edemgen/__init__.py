"""EDEM generator: LAMMPS data files, packings and scenes for the EDEM package."""
