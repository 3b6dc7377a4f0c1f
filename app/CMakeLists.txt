# The caregiver console (Qt Widgets) arrives with its own issue.
