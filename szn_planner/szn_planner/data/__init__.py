"""ETH/UCY data: parsing, leave-one-out splits and SZN training samples."""
