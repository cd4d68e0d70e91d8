# lands with the foundation issue
