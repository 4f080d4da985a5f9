"""mmframework vehicle plugin rami_poc."""
