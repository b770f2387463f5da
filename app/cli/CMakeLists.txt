# rotlab CLI
