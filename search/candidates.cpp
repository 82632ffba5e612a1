// Placeholder until the search issue lands: candidate generation.
namespace beams::search {}
