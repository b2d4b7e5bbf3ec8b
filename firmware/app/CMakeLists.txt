# The flight application (task table and object graph).
