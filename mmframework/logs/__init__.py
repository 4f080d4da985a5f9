"""Vehicle-independent ROS bag layer: write mission logs and ingest them as events.

The submodules are imported explicitly (``mmframework.logs.reader`` etc.) so that
importing this package stays cheap and never pulls in rosbags.
"""
