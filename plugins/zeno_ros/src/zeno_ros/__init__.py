"""mmframework vehicle plugin zeno_ros."""
